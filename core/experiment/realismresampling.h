#pragma once

#include "experiment/realismunits.h"

#include "data/progress.h"

#include <QString>

#include <random>
#include <vector>

namespace failurespot {

// The bootstrap behind the intervals of statistics 2, 3, 4 and 6 (docs/method.md, "Realism
// statistics", intervals): `values[b]` are the statistics of resample b, which draws the file's
// units (RealismUnits: tasks, or trajectories in a one-task file) with replacement, as many as
// there are.
struct RealismResamples
{
    QString unit;      // "tasks", "trajectories", or "groups of tasks"/"groups of trajectories"
    int units = 0;
    unsigned seed = 0;
    std::vector<RealismResample> values;
};

inline constexpr int kRealismResamples = 200;

// How often each of `units` units is drawn in one resample (units draws, uniform, with
// replacement; rng() % units, the same on every platform).
std::vector<int> resampleWeights(int units, std::mt19937 &rng);

// `resamples` resamples from std::mt19937(seed): the same seed gives the same numbers, whatever
// the number of worker threads (the weights are drawn before any statistic is computed). The
// statistics run on one worker thread per core, in batches between progress reports. Throws
// Cancelled when progress returns false.
RealismResamples resampleRealism(const DatasetArrays &data, int resamples = kRealismResamples, unsigned seed = 0,
                                 const ProgressCallback &progress = {});

} // namespace failurespot
