#pragma once

#include "active/selection.h"
#include "active/workbenchlabels.h"
#include "active/workbenchtraining.h"

#include <optional>

namespace failurespot {

// The workbench's loop as one function per job over the loaded data. trainWorkbenchModel calls
// them in order; the learning curves and the random reference reuse the training jobs.

// Weak pretraining: percentiles of the weak supervision fitted on the pool, pseudo-labels as
// targets, the pool as the training set. The result carries the fitted weak supervision.
TrainingResult pretrainOnPseudoLabels(const ExperimentData &d, const std::vector<int> &pool, const DetectorConfig &config,
                                      const TrainingOptions &options, const TrainingSet *validation,
                                      const TrainingCallback &callback = {});

// Fine-tuning from `start` on the human labels of `trajectories` (the pool, or a random draw
// of it for the reference). `used` receives how many labels entered the loss.
TrainingResult fineTuneOnLabels(const ExperimentData &d, const std::vector<int> &trajectories, const WorkbenchLabels &labels,
                                const Detector &start, const TrainingOptions &options, const TrainingSet *validation,
                                const TrainingCallback &callback = {}, int *used = nullptr);

// The band on the evaluation half's successes (by the human label when there is one): the
// rank quantile, or the linear one when there are too few curves for the rank's guarantee.
struct HeldOutBand
{
    std::optional<ConformalBand> band; // none with fewer than 4 successes
    QString note;
};
HeldOutBand calibrateOnHeldOutSuccesses(const ExperimentData &d, const std::vector<int> &evaluation, const WorkbenchLabels &labels,
                                        const std::vector<Eigen::VectorXf> &scores, double alpha, unsigned seed);

// Timestamp AUROC where per-step labels are known, trajectory AUROC (max score before the
// task's shortest rollout, as the experiments) wherever the outcome is known.
struct HeldOutEvaluation
{
    double timestampAuroc = 0.0, trajectoryAuroc = 0.0; // NaN when a class is missing
    int evaluated = 0;
    QString source; // "human labels", "ground truth", "human labels and ground truth", "recorded outcomes"
};
HeldOutEvaluation evaluateOnHeldOut(const ExperimentData &d, const std::vector<int> &evaluation, const WorkbenchLabels &labels,
                                    const std::vector<Eigen::VectorXf> &scores);

// Failure modes of the current model into `m` (suggestions, the clustering, per-mode metrics
// on what the detector was not fine-tuned on), from the loaded actions.
void analyseWorkbenchModes(const ExperimentData &d, const WorkbenchSplit &split, const WorkbenchLabels &labels, unsigned seed,
                           WorkbenchModel &m);

} // namespace failurespot
