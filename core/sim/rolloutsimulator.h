#pragma once

#include "data/progress.h"
#include "episodesimulator.h"

#include <QString>

#include <functional>
#include <memory>
#include <vector>

namespace failurespot {

class FeatureMap;

struct SimulationOptions
{
    QString policy = QStringLiteral("pi0"); // pi0, pi0-fast, openvla
    int tasks = 10;                         // the first N of the ten tasks
    int rolloutsPerTask = 50;
    std::uint64_t seed = 0;
    int featureDim = 256;                   // 0: no vla/features
    FeatureModel featureModel = FeatureModel::V2; // V1: the model of files before calibration
    int frameSize = 128;                    // 0: no frames
    // The cameras rendered when there are frames, in any order: the agent view, when rendered,
    // is the default camera (first in SimulatedRollout and in the file). Only the agent view by
    // default, so files written without --cameras stay byte for byte what they were.
    std::vector<SimCamera> cameras{SimCamera::AgentView};
    int threads = 1;                        // 0: one per core
    int stepLimit = 520;
};

struct SimulationSummary
{
    int written = 0;
    int successes = 0;
    std::vector<FailureMode> modes;         // per trajectory, in file order
};

// Simulates a dataset of rollouts: tasks x rollouts, trajectory i is task i / rollouts,
// rollout i % rollouts. Rollouts run in parallel but are delivered (and written) in order, and
// each depends only on its own seed, so the thread count never changes the result.
class RolloutSimulator
{
public:
    // Throws std::invalid_argument for an unknown policy or out-of-range options.
    explicit RolloutSimulator(const SimulationOptions &options);
    ~RolloutSimulator();

    int count() const { return m_options.tasks * m_options.rolloutsPerTask; }
    const PolicyProfile &policy() const { return m_policy; }
    DatasetInfo datasetInfo() const;

    SimulatedRollout simulate(int index) const;
    // Calls `sink` for every rollout in order; throws Cancelled if `progress` asks to stop.
    void run(const std::function<void(SimulatedRollout &&)> &sink, const ProgressCallback &progress = {}) const;
    // Writes the rollout file (DataError on failure; nothing is left behind when cancelled).
    SimulationSummary write(const QString &path, const ProgressCallback &progress = {}) const;

private:
    SimulationOptions m_options;
    PolicyProfile m_policy;
    std::unique_ptr<FeatureMap> m_features;
};

} // namespace failurespot
