#pragma once

#include "selection.h"

#include "data/progress.h"
#include "model/trainer.h"

#include <vector>

namespace failurespot {

struct ActiveLearningOptions
{
    SelectionStrategy strategy = SelectionStrategy::Entropy;
    int rounds = 1;
    int budgetPerRound = 1;       // trajectories a human labels per round
    TrainingOptions training;     // fine-tuning after each round
    bool fromStartEachRound = true; // fine-tune the pretrained model on all labels so far (true) or continue from the last round
    unsigned seed = 0;
};

struct ActiveLearningRound
{
    int round = 0;                         // 1-based
    std::vector<RankedTrajectory> picked;  // indices into the TrainingSet's trajectories
    Detector detector;                     // after fine-tuning on every label so far
};

// Rounds of selection and retraining: score the unlabeled trajectories of `pool` with the
// current detector, pick the budget by the strategy, reveal their timestep labels (pool.targets
// holds them; only picked trajectories enter the loss), fine-tune, repeat. `initiallyLabeled`
// trajectories are never proposed. Throws Cancelled when `progress` returns false.
std::vector<ActiveLearningRound> runActiveLearning(const Detector &pretrained, const TrainingSet &pool,
                                                   const std::vector<char> &initiallyLabeled,
                                                   const ActiveLearningOptions &options,
                                                   const ProgressCallback &progress = {});

} // namespace failurespot
