#pragma once

#include "actionsignals.h"

#include "data/trajectory.h"

#include <QString>

#include <optional>
#include <vector>

namespace failurespot {

// Linear interpolation between order statistics (numpy.percentile's default): position
// q/100 * (n - 1) in the sorted values. q in [0, 100]; values must not be empty.
double percentile(std::vector<float> values, double q);

// The signals of one trajectory: from its action chunks, or, for the real pi0 statistics that
// carry no chunks, from the named per-step signals as a documented proxy (chunk_mse for c_t,
// action_norm for both r_t and r_exec_t). Throws DataError when neither is present.
ActionSignals signalsForTrajectory(const DatasetInfo &dataset, const TrajectoryInfo &info,
                                   const TrajectoryData &data);

// Everything needed to turn signals into pseudo-labels the same way at training and at
// scoring time (it is saved with a model).
struct WeakSupervision
{
    SignalWeights weights;
    double sLow = 0.0;  // 1st percentile of s over the training timestamps
    double sHigh = 1.0; // 99th percentile
    QString etaRule;    // how eta1/eta2 were chosen, for reports
    double separability = 0.0; // trajectory AUROC of mean s at the chosen etas (NaN if unknown)
};

struct WeakSupervisionOptions
{
    std::optional<float> eta1, eta2; // fixed by the user; otherwise chosen by the rule
    float beta = 0.8f;
};

// Fits on the training trajectories only. `failed[i]` is trajectory i's outcome (1 = failed)
// or -1 when unknown; the etas the user did not fix are chosen to maximise how well the mean
// s of a trajectory separates failed from successful training trajectories (trajectory-level
// AUROC, no timestamp labels used), over the grid {-1, -0.5, -0.25, 0, 0.25, 0.5, 1}. With no
// usable outcomes the free etas are 0 (consistency only, whose direction is unambiguous).
WeakSupervision fitWeakSupervision(const std::vector<ActionSignals> &training,
                                   const std::vector<int> &failed,
                                   const WeakSupervisionOptions &options = {});

// clip((s - s_low) / (s_high - s_low + 1e-8), 0, 1)
Eigen::VectorXf pseudoLabels(const ActionSignals &signals, const WeakSupervision &model);

} // namespace failurespot
