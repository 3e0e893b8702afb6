#pragma once

#include "network.h"

#include <Eigen/Core>

#include <vector>

namespace failurespot {

// What a detector is trained against (the CLI's --labels and the experiments' variants).
enum class LabelSource {
    Weak,       // soft BCE against the action-derived pseudo-labels
    Timestamp,  // BCE against per-timestep labels of the trajectories that carry them
    Trajectory, // BCE against the trajectory outcome broadcast to every step (SAFE-LSTM)
    Cumulative, // SAFE-MLP: s_t = sum_{tau<=t} p_tau, loss +s_t on successes, -s_t on failures
};

QString labelSourceName(LabelSource source);
bool parseLabelSource(const QString &name, LabelSource &source);

// The loss of one batch. Rows carry a weight that already includes the per-trajectory
// averaging (1/T_i) and the batch normalisation, so the loss is sum_r weight_r * loss_r.
// Returns the loss and writes d loss / d logit per row.
//  - Bce modes: loss_r = -[y log p + (1-y) log(1-p)] computed from logits stably.
//  - Cumulative: loss_r = sign_j * s_r (sign +1 success, -1 failure), s the cumulative sum of
//    p within the row's segment.
double batchLoss(LabelSource source, const Eigen::Ref<const Eigen::VectorXf> &logits,
                 const Eigen::Ref<const Eigen::VectorXf> &targets,
                 const Eigen::Ref<const Eigen::VectorXf> &weights, const std::vector<int> &offsets,
                 const std::vector<int> &segmentFailed, Eigen::VectorXf &dLogits);

} // namespace failurespot
