#pragma once

#include "data/trajectory.h"

#include <Eigen/Core>

namespace failurespot {

// The method's three action-derived signals for one trajectory, one value per timestamp
// (docs/method.md, "Weak supervision").
struct ActionSignals
{
    Eigen::VectorXf consistency;    // c_t
    Eigen::VectorXf magnitude;      // r_t, full chunk
    Eigen::VectorXf execMagnitude;  // r_exec_t, first K actions
};

// chunks: T x (H * D), row t holds a_t^1 .. a_t^H. K executed per step.
//   c_t = (1/M) sum_{j=1..M} || a_{t-1}^{K+j} - a_t^j ||,  M = min(K, H - K);  c_1 = 0
//   (when M = 0, that is H = K, the last action of the previous chunk is compared with the
//   first of the current one, which for H = K = 1 is the method's || a_{t-1} - a_t ||)
//   r_t = (1/H) sum_j || a_t^j ||,  r_exec_t = (1/K) sum_{j<=K} || a_t^j ||
ActionSignals computeActionSignals(const Eigen::Ref<const RowMatrixXf> &chunks, int chunkSize,
                                   int execSteps, int actionDim);

// E_t = beta E_{t-1} + (1 - beta) u_t, E_1 = u_1.
Eigen::VectorXf exponentialMovingAverage(const Eigen::Ref<const Eigen::VectorXf> &u, float beta);

struct SignalWeights
{
    float eta1 = 1.0f; // full-chunk magnitude
    float eta2 = 1.0f; // executed magnitude
    float beta = 0.8f; // EMA smoothing
};

// s_t = [c + E(c)] + eta1 [r + E(r)] + eta2 [r_exec + E(r_exec)]
Eigen::VectorXf combineSignals(const ActionSignals &signals, const SignalWeights &weights);

} // namespace failurespot
