#pragma once

#include "detectorconfig.h"
#include "loss.h"
#include "tasknormalizer.h"
#include "trainer.h"

#include <QString>

#include <optional>
#include <vector>

namespace failurespot {

// A way to train a detector from trajectory outcomes alone (no timestamp labels): what
// `failurespot-cli train --labels trajectory --method NAME` and the workbench's trajectory-label
// start train. The names are the experiment runner's method names (docs/method.md), so a
// results.json's "recommended_method" names one of them.
struct TrajectoryMethod
{
    QString name;
    QString summary;                 // one line for --help and the workbench's note
    LabelSource loss = LabelSource::Cumulative;
    std::optional<DetectorKind> head; // none: the caller's --model decides
    // Per-task statistics of h_t instead of the pooled z-scoring (TrainingOptions::taskNormalization).
    std::optional<TaskNormalization> taskNormalization;
    bool balanceOutcomes = false;    // SAFE's inverse outcome frequency weights on BCE batches
    int epochs = 30;                 // the experiments' epochs for it
    // The task-predictive directions projected out of h_t (TrainingOptions::taskProjection).
    bool taskProjection = false;

    // Sets what this method decides in a training request: the normalisation, the projection
    // and the outcome weights (the caller keeps its epochs, seed and learning rate).
    void configure(TrainingOptions &options) const;
};

// The method trained when nothing else is asked: the one issue 28's pre-registered rule names
// as "recommended_method" in the results.json of the real pi0.5 RoboCasa hidden states
// (docs/results.md; docs/method.md, "Training from trajectory outcomes").
QString recommendedTrajectoryMethod();

// Every method the product can train from outcomes, the recommended one first.
const std::vector<TrajectoryMethod> &trajectoryMethods();

// The method of that name (case-insensitive), or none.
std::optional<TrajectoryMethod> findTrajectoryMethod(const QString &name);

} // namespace failurespot
