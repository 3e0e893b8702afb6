#pragma once

#include "experiment/learningcurve.h"

#include <atomic>

namespace failurespot::cli {

// `experiment --table learning-curve`: runs the curves with progress on stderr, then writes a
// PNG per dataset and start (seen and unseen timestamp AUROC) under DIR/figures/.
int runLearningCurveTable(const LearningCurvePlan &plan, bool figures, std::atomic<bool> &cancel);

} // namespace failurespot::cli
