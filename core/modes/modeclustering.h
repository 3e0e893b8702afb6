#pragma once

#include "eval/clusteragreement.h"
#include "modes/modefeatures.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace failurespot {

// Failed trajectories grouped by their ModeFeatures, without labels.
struct ModeClustering
{
    int k = 0;
    std::vector<int> assignment;        // per input, in [0, k)
    Eigen::MatrixXd centroids;          // k x kModeFeatureCount, standardized space (sd units)
    std::vector<QString> names;         // per cluster: a mode name (clusterModeName)
    std::vector<QString> descriptions;  // per cluster: "high repetition (+1.8 sd), ..."
    double silhouette = 0.0;            // mean silhouette of the chosen k (0 for one cluster)
    QString criterion;                  // how k was chosen, for reports
    Eigen::VectorXd mean, scale;        // the standardization: z = (x' - mean) / scale, x' log-scaled
};

// Puts the scale statistics (consistency, magnitudes, their variances, path length, net
// displacement) on a log scale, z-scores every feature over the inputs (a constant feature
// becomes 0), runs k-means++ with restarts for every k in [kMin, kMax] (capped at n - 1) and
// keeps the k with the highest mean silhouette. Deterministic for a seed. Fewer than kMin + 1
// inputs give one cluster.
ModeClustering clusterModes(const std::vector<ModeFeatures> &features, unsigned seed, int kMin = 2,
                            int kMax = 6);

// The mode a standardized centroid looks like. Scores, in sd units:
//   repeated-grasp: max(repetition, gripper toggling) -- the same motion or grasp again and again
//   stagnation:     -(path length + executed magnitude) / 2 -- the arm hardly moves
//   swinging:       (path length + executed magnitude variance - straightness) / 3 -- a lot of
//                   motion, of changing size, that goes nowhere
//   drop:           straightness -- among failures, purposeful motion that goes somewhere: the
//                   policy carries on as if it still held the object, and nothing in the actions
//                   says it fell, so this is the weakest rule (only the frames would confirm it)
// The highest score wins when it reaches 0.5 sd; otherwise "other".
QString clusterModeName(const Eigen::Ref<const Eigen::VectorXd> &centroid);

// The (up to three) features furthest from the mean, at least 0.5 sd away.
QString describeCentroid(const Eigen::Ref<const Eigen::VectorXd> &centroid);

// Per input: the majority tag (ties: alphabetical) among the tagged members of its cluster, or
// the cluster's name when none of them is tagged. An empty tag means untagged.
std::vector<QString> suggestModes(const ModeClustering &c, const std::vector<QString> &tags);

} // namespace failurespot
