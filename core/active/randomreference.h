#pragma once

#include "active/annotationcost.h"
#include "active/auditset.h"
#include "active/knownlabels.h"
#include "model/detector.h"

#include <atomic>

namespace failurespot {

// What the Model tab draws beside its learning curve: the audit timestamp AUROC a random
// choice of the same number of labels would have given, fine-tuned from the same start model
// as the workbench fine-tunes and measured on the same audit labels as the current model.
struct RandomReferencePoint
{
    int labels = 0;
    double seconds = 0.0;        // mean annotator time of the drawn labels (recorded, else predicted)
    double timestampAuroc = 0.0; // mean over the draws with a defined AUROC
    int draws = 0;
};

struct RandomReference
{
    std::vector<RandomReferencePoint> points;
    // "ground truth": random non-audit trajectories with the file's per-step labels; "your
    // labels": random subsets of the non-audit trajectories labeled so far (the order without
    // the strategy).
    QString source;
};

// Up to five label counts evenly spaced up to `labelsSoFar`, `draws` random draws each (seeded).
// Empty when there are no labels, no labels to draw from, or the audit labels give no AUROC.
// Returns what it has when `cancel` is set.
RandomReference randomReferenceCurve(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                                     const Detector &start, int labelsSoFar, const TrainingOptions &options, int draws,
                                     unsigned seed, const AnnotationCostModel &cost, const std::atomic<bool> *cancel = nullptr);

} // namespace failurespot
