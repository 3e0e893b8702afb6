#pragma once

#include "experiment/realismdetection.h"
#include "experiment/realismresampling.h"
#include "experiment/realismstatistics.h"

namespace failurespot {

// Statistics that decide whether trajectory labels are enough for failure detection on a
// rollout file, computed the same way on simulated and real data so the two can be compared
// (`failurespot-cli realism`; definitions in docs/method.md, "Realism statistics").
struct RealismReport
{
    QString path;
    int trajectories = 0, failures = 0, tasks = 0, featureDim = 0;
    long long rows = 0;
    int seeds = 0;

    EarlyPredictability early;        // 1 and 5
    double taskShare = 0.0;           // 2
    int effectiveDimension = 0;       // 3, at 90 % of the variance
    TemporalSmoothness smoothness;    // 4
    ActionSide action;                // 6
    RealismResamples resamples;       // 2, 3, 4 and 6 of each bootstrap resample, for their intervals
};

struct RealismOptions
{
    int seeds = 3;
    ExperimentOptions training;       // SAFE-MLP as the experiments train it; seed set per seed
    int resamples = kRealismResamples; // 0: no intervals for 2, 3, 4 and 6
    unsigned resampleSeed = 0;
};

// Throws DataError naming the file, the first offending trajectory and the field when a
// trajectory has no outcome (success) or no features (vla/features): without them none of the
// statistics means anything. Cheap: metadata only, so every input is checked before any work.
void checkRealismInput(const RolloutDataset &dataset);

// Replicates of one source (files of one simulator made with different seeds) must be
// different files with the same tasks and the same feature width; throws DataError naming the
// first file that differs from the first replicate and the field (task_id, vla/features).
void checkRealismReplicates(const std::vector<const RolloutDataset *> &replicates);

// The whole report for one file: loads it once, then every statistic. Throws DataError,
// Cancelled (progress returned false, or options.training.cancel was set).
RealismReport computeRealism(const RolloutDataset &dataset, const RealismOptions &options,
                             const ProgressCallback &progress = {});

// The same from data already loaded (tests build DatasetArrays in memory).
RealismReport computeRealism(const DatasetArrays &data, const RealismOptions &options,
                             const ProgressCallback &progress = {});

} // namespace failurespot
