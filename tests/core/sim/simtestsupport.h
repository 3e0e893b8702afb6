#pragma once

#include "sim/rolloutsimulator.h"

#include <algorithm>
#include <vector>

// What the simulator's suites measure rollouts with.
namespace simtestsupport {

// Every rollout of `options`, in order, kept in memory.
inline std::vector<failurespot::SimulatedRollout> simulateAll(const failurespot::SimulationOptions &options)
{
    std::vector<failurespot::SimulatedRollout> all;
    failurespot::RolloutSimulator(options).run([&](failurespot::SimulatedRollout &&r) { all.push_back(std::move(r)); });
    return all;
}

// How much consecutive chunks disagree where they overlap: the mean over t in [begin, end) and j
// of the distance (translation part) between step K + j of chunk t - 1 and step j of chunk t,
// squared when `squared`.
inline double chunkOverlapDifference(const failurespot::TrajectoryData &d, int K, int begin, int end, bool squared)
{
    double sum = 0;
    int count = 0;
    for (int t = std::max(begin, 1); t < end; ++t)
        for (int j = 0; j + K < d.chunkSize; ++j) {
            const auto difference = d.chunkAction(t - 1, K + j).head<3>() - d.chunkAction(t, j).head<3>();
            sum += squared ? difference.squaredNorm() : difference.norm();
            ++count;
        }
    return count ? sum / count : 0.0;
}

} // namespace simtestsupport
