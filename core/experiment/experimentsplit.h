#pragma once

#include "data/rolloutdataset.h"

#include <vector>

namespace failurespot {

// The evaluation protocol's split of one policy dataset for one seed: 30 % of the tasks seen
// (kSeenTaskFraction: 3 of 10, as the paper; 4 of 12), the rest unseen; 60 % of each seen
// task's rollouts train, 40 % are the seen evaluation set (whose successes calibrate the
// conformal band); every unseen-task rollout is evaluated only.
//
// A dataset of one task (most labs label one task at a time) splits its rollouts instead:
// within each recorded outcome (stratified, seeded) 60 % train and 40 % are the held-out
// evaluation set of the same task; there is no unseen set and "unseen" is not applicable.
struct ExperimentSplit
{
    std::vector<int> seenTasks, unseenTasks;
    std::vector<int> train, seenEval, unseenEval; // dataset trajectory indices, ascending
    bool singleTask = false;                      // rollouts split, not tasks: unseenEval is empty
};

// What the outputs print for an unseen-task number of a single-task dataset.
inline constexpr const char *kNotApplicableUnseen = "n/a (one task)";

inline constexpr double kSeenTaskFraction = 0.3;

// round(seenFraction * tasks), at least 1 and at most tasks - 1 (tasks >= 2).
int seenTaskCount(int tasks, double seenFraction = kSeenTaskFraction);

// Throws DataError when the dataset has no trajectories.
ExperimentSplit makeExperimentSplit(const RolloutDataset &dataset, unsigned seed,
                                    double seenFraction = kSeenTaskFraction, double trainFraction = 0.6);

} // namespace failurespot
