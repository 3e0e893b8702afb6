#pragma once

#include "active/selection.h"

#include "data/progress.h"
#include "model/trainer.h"

#include <functional>
#include <vector>

namespace failurespot {

// Replaces the strategy (the experiments' ground-truth reference): given the unlabeled
// candidates (trajectory indices) and how many to take, returns them in order.
using TrajectoryPicker = std::function<std::vector<int>(const std::vector<int> &candidates, int count)>;

struct ActiveLearningOptions
{
    SelectionStrategy strategy = SelectionStrategy::Entropy;
    // Labels after each round, cumulative and increasing (e.g. 2, 4, 7, ...); one round each.
    std::vector<int> schedule;
    std::vector<int> candidates;  // trajectories that may be proposed; empty: all of the pool
    TrainingOptions training;     // fine-tuning after each round
    // true: each round fine-tunes the pretrained model on all labels so far (the workbench);
    // false: it continues from the previous round's model (warm start), on all labels so far.
    bool fromStartEachRound = true;
    unsigned seed = 0;
    TrajectoryPicker picker;      // set: used instead of the strategy
};

struct ActiveLearningRound
{
    int round = 0;                         // 1-based
    std::vector<RankedTrajectory> picked;  // indices into the TrainingSet's trajectories
    Detector detector;                     // after fine-tuning on every label so far
};

// Called after each round; return false to stop (the rounds so far are returned).
using RoundCallback = std::function<bool(const ActiveLearningRound &)>;

// Rounds of selection and retraining: score the unlabeled candidates of `pool` with the current
// detector, pick up to the round's budget by the strategy, reveal their timestep labels
// (pool.targets holds them; only picked trajectories enter the loss), fine-tune, repeat.
// `initiallyLabeled` trajectories are never proposed. The embedding of a trajectory (diverse,
// stratified) is its mean raw feature vector. Throws Cancelled when `progress` returns false.
std::vector<ActiveLearningRound> runActiveLearning(const Detector &pretrained, const TrainingSet &pool,
                                                   const std::vector<char> &initiallyLabeled,
                                                   const ActiveLearningOptions &options,
                                                   const ProgressCallback &progress = {},
                                                   const RoundCallback &onRound = {});

// Cumulative labels after each round: round(k * roundFraction * n) for k = 1.. until
// maxFraction * n, rounds that would add nothing skipped (2.5 % of 90: 2, 4, 7, 9, ...).
std::vector<int> labelSchedule(int n, double roundFraction, double maxFraction);

} // namespace failurespot
