#pragma once

#include "modes/modeclustering.h"

#include "data/trajectory.h"

#include <QString>

#include <vector>

namespace failurespot {

class RolloutDataset;
struct ActionSignals;

// What discovery needs per trajectory of a dataset (all vectors in dataset order).
struct ModeDiscoveryInput
{
    std::vector<char> deviated;      // 1: a failure or a recovered deviation, clustered
    std::vector<int> onset;          // the onset to look after (annotated, else detected), -1 unknown
    std::vector<QString> tag;        // the annotator's (or simulator's) mode, "" untagged
    std::vector<ActionSignals> const *signals = nullptr; // c, r, r_exec per trajectory
    // The trajectories' chunks and actions when the caller holds them (DatasetArrays::actions);
    // without, each deviating trajectory is read from the dataset.
    std::vector<TrajectoryData> const *actions = nullptr;
    unsigned seed = 0;
};

// The failure modes of a dataset, found from the actions after each onset.
struct ModeDiscovery
{
    std::vector<int> trajectories;   // dataset indices that were clustered, ascending
    ModeClustering clustering;       // over `trajectories`
    std::vector<QString> suggestion; // per clustered trajectory: suggestModes (tag majority, else the cluster's name)
    double purity = 0.0;             // of the clusters against the tags (NaN without tags)
    double adjustedRand = 0.0;       // ARI against the tags (NaN without tags)
    int tagged = 0;                  // clustered trajectories that carry a tag
    // Per dataset index: the suggestion ("" when not clustered).
    std::vector<QString> suggestionByTrajectory;
};

// Reads each deviating trajectory's actions (from input.actions, else the dataset, one at a time), computes its ModeFeatures and
// clusters them. Fewer than three deviating trajectories give one cluster. Throws DataError.
ModeDiscovery discoverModes(const RolloutDataset &dataset, const ModeDiscoveryInput &input);

} // namespace failurespot
