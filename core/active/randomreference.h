#pragma once

#include "active/workbenchlabels.h"
#include "active/workbenchsplit.h"
#include "model/detector.h"

#include <atomic>

namespace failurespot {

// What the Model tab draws beside its learning curve: the held-out timestamp AUROC a random
// choice of the same number of labels would have given, fine-tuned from the same pretrained
// model as the workbench fine-tunes.
struct RandomReferencePoint
{
    int labels = 0;
    double timestampAuroc = 0.0; // mean over the draws with a defined AUROC
    int draws = 0;
};

struct RandomReference
{
    std::vector<RandomReferencePoint> points;
    // "ground truth": random pool trajectories with the file's per-step labels; "your labels":
    // random subsets of the pool trajectories labeled so far (the order without the strategy).
    QString source;
};

// Up to five label counts evenly spaced up to `labelsSoFar`, `draws` random draws each (seeded).
// Empty when there are no labels, nothing to evaluate on, or no labels to draw from. Returns
// what it has when `cancel` is set.
RandomReference randomReferenceCurve(const ExperimentData &d, const WorkbenchSplit &split, const WorkbenchLabels &labels,
                                     const Detector &pretrained, int labelsSoFar, const TrainingOptions &options, int draws,
                                     unsigned seed, const std::atomic<bool> *cancel = nullptr);

} // namespace failurespot
