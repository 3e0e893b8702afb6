#pragma once

#include "active/selection.h"

#include "data/progress.h"
#include "model/trainer.h"

#include <cmath>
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
    // Audit labels: after round k, round(auditShare x schedule[k]) of the labels so far are
    // audit draws, taken in `auditOrder` (a uniformly random order of the candidates; empty: a
    // shuffle seeded by `seed`) from the unlabeled ones. They are revealed but never trained on:
    // they measure the detector (and reward the auto order's bandit).
    double auditShare = 0.0;
    std::vector<int> auditOrder;
    // Predicted annotator-seconds per pool trajectory (entropy-per-second); empty: 1 each.
    std::vector<double> cost;
};

struct ActiveLearningRound
{
    int round = 0;                         // 1-based
    std::vector<RankedTrajectory> picked;  // indices into the TrainingSet's trajectories, trained on
    std::vector<int> audit;                // this round's audit draws, not trained on
    std::vector<int> auditSoFar;           // every audit draw up to and including this round
    SelectionStrategy arm = SelectionStrategy::Entropy; // the strategy that picked (auto: the bandit's draw)
    // Auto: the timestamp AUROC on auditSoFar of the model before and after the round (NaN
    // when the audit labels lack a class) and the bandit's reward from them.
    double auditBefore = std::nan(""), auditAfter = std::nan(""), reward = std::nan("");
    Detector detector;                     // after fine-tuning on every trained label so far
};

// Called after each round; return false to stop (the rounds so far are returned).
using RoundCallback = std::function<bool(const ActiveLearningRound &)>;

// Rounds of selection and retraining: score the unlabeled candidates of `pool` with the current
// detector, draw the round's audit share at random, pick the rest of the round's budget by the
// strategy (auto: the arm StrategyBandit draws, rewarded after the round by the change of the
// audit AUROC), reveal their timestep labels (pool.targets holds them; only picked
// trajectories enter the loss, never audit ones), fine-tune, repeat.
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

// Audit labels among `labels` so far: round(share x labels), half up, at most all of them.
int auditCount(double share, int labels);

// Timestamp AUROC of `detector` on the trajectories `which` of `pool` (their targets as labels),
// NaN without both classes. No interval: the bandit's reward and quick checks.
double pooledTimestampAuroc(const Detector &detector, const TrainingSet &pool, const std::vector<int> &which);

} // namespace failurespot
