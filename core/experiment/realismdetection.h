#pragma once

#include "experiment/experimentmethods.h"

#include "data/progress.h"

#include <QString>

#include <array>
#include <vector>

namespace failurespot {

// The realism report's detection statistics (docs/method.md, "Realism statistics"): how early
// trajectory labels let SAFE-MLP tell failures apart (1), how much of that survives unseen
// tasks (5), and what the actions alone give (6).

// One value per seed (NaN where it is undefined, e.g. an AUROC whose evaluated set lacks a
// class) and their mean over the seeds where it is defined.
struct SeededValue
{
    std::vector<double> perSeed;

    int defined() const;
    double mean() const; // NaN when no seed is defined
};

// The fractions q of the task's shortest rollout that statistic 1 scores from; the last is 1,
// the protocol's own window.
const std::array<double, 4> &earlyFractions();

// The window of "the first q": t < max(1, ceil(q m)) for a task whose shortest rollout has m
// timestamps. (For the four fractions, q * m in double is exact wherever q m is a whole number,
// checked for every m below 10^6, so ceil needs no slack.)
int earlyWindow(double q, int taskMinStep);

// Trajectory AUROC (failed = positive) over `evaluated` of each trajectory's score
// max_{t < min(T, earlyWindow(q, m))} scores_t, m the task's shortest rollout in the whole
// dataset. NaN when the evaluated trajectories lack a class.
double earlyTrajectoryAuroc(const std::map<int, Eigen::VectorXf> &scores, const std::vector<int> &evaluated,
                            const DatasetArrays &data, double q);

struct EarlyPredictability
{
    bool applicable = false;
    QString reason;                           // why not, when not applicable
    // One task: the split held out rollouts of that task, so `seen` is the held-out set and
    // `unseen` and `gap` stay empty (kNotApplicableUnseen).
    bool singleTask = false;
    std::array<SeededValue, 4> seen, unseen;  // per earlyFractions()
    SeededValue gap;                          // statistic 5: seen - unseen at q = 1, per seed
};

// Statistics 1 and 5: for each seed 0..seeds-1 the protocol's split (makeExperimentSplit),
// SAFE-MLP trained once through runMethod (options as given, seed set per seed), and every q
// evaluated from the same scores. A one-task file gets the split of its rollouts (singleTask).
// Not applicable (with the reason) when seeds < 1 (statistics 1 and 5 are then left out, as when
// only the cheap statistics are wanted). Throws Cancelled when progress returns false or
// options.cancel is set.
EarlyPredictability earlyPredictability(const DatasetArrays &data, int seeds, const ExperimentOptions &options,
                                        const ProgressCallback &progress = {});

// Statistic 6, the action side.
struct ActionSide
{
    bool applicable = false;
    QString reason;
    double stacAuroc = 0.0;        // STAC-Single: max c_t over t < task_min_step, every trajectory
    std::array<double, 10> ratio{}; // mean c_t of failures / of successes per decile of t/T (NaN: undefined)
    double meanRatio = 0.0;        // over the deciles where the ratio is defined
};

// What one trajectory contributes to statistic 6, so that the statistic of any multiset of
// trajectories (a bootstrap resample) follows without reading c_t again.
struct TrajectoryActionSide
{
    int failed = 0;
    double stacScore = 0.0;             // max c_t over t < task_min_step
    std::array<double, 10> decileMean{}; // mean c_t over the decile's timesteps (NaN: none there)
};

// Why statistic 6 does not apply to the file; empty when it does. Without action signals, or
// with chunks that do not overlap (H = K) and no chunk_mse signal, as STAC in the experiments.
QString actionSideNotApplicable(const DatasetArrays &data);

// Per trajectory in dataset order, from data.signals[i].consistency (c_t from overlapping
// chunks, or the file's chunk_mse).
std::vector<TrajectoryActionSide> trajectoryActionSides(const DatasetArrays &data);

// Statistic 6 over `trajectories` (indices into `parts`, repeats allowed: each counts as often
// as it appears).
ActionSide summariseActionSide(const std::vector<TrajectoryActionSide> &parts, const std::vector<int> &trajectories);

// Statistic 6 over every trajectory of the file (n/a with the reason where it does not apply).
ActionSide actionSide(const DatasetArrays &data);

} // namespace failurespot
