#pragma once

#include "simrandom.h"

#include <Eigen/Core>

namespace failurespot {

class FeatureMap;

// When the rollout deviates and how strongly, as the representation sees it.
struct DeviationState
{
    int tDev = -1, tRec = -1;  // timestamps; -1: none
    double sensitivity = 1.0;  // how much of the deviation reaches the representation
    int dipAt = -1;            // a transient dip of confidence (successes too), timestamp
    double dipDepth = 0.0;
};

// The calibrated (V2) latent of the simulated policy's hidden state. Each mechanism answers a
// statistic measured on real pi0.5 hidden states (docs/simulator.md):
// - every rollout has its own scene (layout, lighting, distractors), constant over the rollout,
//   and a slow drift, so the task explains only part of the variance (task share) and the
//   representation has many independent directions (effective dimension);
// - a start that will fail is shifted along a task-specific "unlucky" direction of the scene
//   (a bad object pose, an awkward initial state): the failure is partly visible from t = 0,
//   but only to a detector that has seen the task (early predictability, seen/unseen gap);
// - the policy's doubt rises slowly after t_dev, and successes have doubting moments of their
//   own; doubt (and an unlucky start) makes the sampled chunks noisier where they are not
//   executed (the action-side statistic), so the rollout itself stays V1's.
class CalibratedLatent
{
public:
    CalibratedLatent(SimRandom &rng, bool plannedFailure, int execSteps);

    // The policy's doubt at timestamp t without noise: 0 when all is well.
    double doubt(int t, const DeviationState &deviation) const;
    // 1 + the scale of the extra chunk noise at timestamp t (1: a healthy, confident policy).
    double actionNoiseScale(int t, const DeviationState &deviation) const;
    // The latent at timestamp t; `situation` is stage, phase, done, position, opening, held
    // (8 values, as in V1). Advances the drift: call once per timestamp, in order.
    Eigen::VectorXf latent(int t, const DeviationState &deviation, const Eigen::VectorXf &situation,
                           const FeatureMap &map, int taskId);

private:
    SimRandom &m_rng;
    double m_execSteps;
    Eigen::VectorXf m_scene; // unit-variance draw, before the unlucky shift
    Eigen::VectorXf m_drift;
    double m_unluckiness = 0.0; // N(0, 1), shifted for a start that will fail
};

} // namespace failurespot
