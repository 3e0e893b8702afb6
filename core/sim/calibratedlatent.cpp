#include "calibratedlatent.h"

#include "featuremap.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

constexpr int kDriftDim = 12;
constexpr int kWhiteDim = 5;

// The calibrated scales, each set from the statistic it answers (docs/simulator.md, measured with
// `failurespot-cli realism` against ../shared/data/pi05-robocasa and pi0-libero10):
constexpr double kTaskScale = 0.6;        // 2 task share: 0.17 (real 0.175)
constexpr double kSceneScale = 0.8;       // 2 and 3: per-rollout variance; effective dimension
constexpr double kUnluckyShift = 1.2;     // 1 early predictability and 5 the seen/unseen gap
constexpr double kDriftScale = 0.6;       // 3 effective dimension
constexpr double kDriftPerQuery = 0.8;    // 4 lag-1 autocorrelation (per 5 env steps)
constexpr double kPostDeviationDoubt = 0.5; // 1 at q = 1: how much t_dev adds late
constexpr double kDoubtNoise = 4.0;       // 6 extra noise on the unexecuted actions per unit of doubt
constexpr double kUnluckyNoise = 0.5;     // 6 STAC AUROC: an unlucky start samples noisier chunks
constexpr double kWhiteScale = 0.3;       // per-step noise (as in V1)

} // namespace

CalibratedLatent::CalibratedLatent(SimRandom &rng, bool plannedFailure, int execSteps)
    : m_rng(rng), m_execSteps(execSteps), m_scene(FeatureMap::kSceneDim), m_drift(kDriftDim)
{
    for (int i = 0; i < m_scene.size(); ++i)
        m_scene[i] = float(m_rng.normal());
    for (int i = 0; i < m_drift.size(); ++i)
        m_drift[i] = float(m_rng.normal());
    m_unluckiness = m_rng.normal() + (plannedFailure ? kUnluckyShift : 0.0);
}

double CalibratedLatent::doubt(int t, const DeviationState &d) const
{
    const double k = m_execSteps;
    double doubt = 0.0;
    if (d.tDev >= 0 && t > d.tDev) {
        doubt = kPostDeviationDoubt * d.sensitivity * (1.0 - std::exp(-(t - d.tDev) * k / 60.0));
        if (d.tRec >= 0 && t >= d.tRec)
            doubt *= std::exp(-(t - d.tRec + 1) * k / 20.0);
    }
    if (d.dipAt >= 0 && t >= d.dipAt)
        doubt += d.dipDepth * std::exp(-double(t - d.dipAt) * k / 25.0);
    return doubt;
}

double CalibratedLatent::actionNoiseScale(int t, const DeviationState &deviation) const
{
    return 1.0 + kDoubtNoise * (doubt(t, deviation) + kUnluckyNoise * std::max(0.0, m_unluckiness));
}

Eigen::VectorXf CalibratedLatent::latent(int t, const DeviationState &deviation, const Eigen::VectorXf &situation,
                                         const FeatureMap &map, int taskId)
{
    const double confidence = 1.0 - doubt(t, deviation) + 0.08 * m_rng.normal();
    const double rho = std::pow(kDriftPerQuery, m_execSteps / 5.0); // the same drift per env step for every K
    for (int i = 0; i < m_drift.size(); ++i)
        m_drift[i] = float(rho * m_drift[i] + std::sqrt(1.0 - rho * rho) * m_rng.normal());
    // The scene's component along the task's unlucky direction is the rollout's unluckiness.
    const Eigen::VectorXf direction = map.unluckyDirection(taskId);
    const Eigen::VectorXf scene = m_scene + float(m_unluckiness - m_scene.dot(direction)) * direction;

    Eigen::VectorXf z(FeatureMap::kLatentDimV2);
    int i = 0;
    z.segment(i, FeatureMap::kTaskEmbeddingDim) = float(kTaskScale) * map.taskEmbedding(taskId);
    i += FeatureMap::kTaskEmbeddingDim;
    z.segment(i, situation.size()) = situation;
    i += int(situation.size());
    z[i++] = float(1.2 * (2.0 * confidence - 1.0));
    z[i++] = float(-0.9 * (2.0 * confidence - 1.0));
    z[i++] = float(0.6 * confidence * confidence);
    z.segment(i, scene.size()) = float(kSceneScale) * scene;
    i += int(scene.size());
    z.segment(i, kDriftDim) = float(kDriftScale) * m_drift;
    i += kDriftDim;
    while (i < FeatureMap::kLatentDimV2)
        z[i++] = float(kWhiteScale * m_rng.normal());
    return z;
}

} // namespace failurespot
