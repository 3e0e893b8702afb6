#pragma once

#include "experiment/learningcurve.h"

#include <atomic>

namespace failurespot::cli {

// `experiment --table learning-curve`: runs the curves with progress on stderr, then writes a
// PNG per dataset and start (seen and unseen timestamp AUROC) under DIR/figures/.
int runLearningCurveTable(const LearningCurvePlan &plan, bool figures, std::atomic<bool> &cancel);

// The PNGs of learning-curves.json's results under DIR/figures/; the paths written.
QStringList renderLearningCurveFigures(const QJsonObject &results, const QString &outputDir, QString *error);

} // namespace failurespot::cli
