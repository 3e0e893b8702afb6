#pragma once

#include <QJsonObject>
#include <QStringList>

namespace failurespot::cli {

// The experiment's PNG figures from results.json and the stored scores: per dataset the
// balanced-accuracy vs detected-onset trade-off over the 15 alphas (unseen tasks), the
// data-scaling heatmap when the scaling cells exist, and example score curves of
// FailureSpot-MLP with the band and both onsets. Returns the files written.
QStringList renderExperimentFigures(const QJsonObject &results, const QString &outputDir, QString *error);

} // namespace failurespot::cli
