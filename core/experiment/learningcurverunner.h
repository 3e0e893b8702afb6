#pragma once

#include "experiment/experimentcells.h"
#include "experiment/experimentrunner.h"
#include "experiment/learningcurve.h"

#include <QDir>
#include <QJsonObject>
#include <map>

namespace failurespot {

// Every dataset x start x strategy x seed curve of the plan's shard. Loads each dataset (and
// its labels) first, records the configuration in DIR/experiment.json (refused when the folder
// holds cells of another configuration), reads finished curves back from
// DIR/cells/<dataset>/learning-curve/<start>/<strategy>/seed<k>.json (a corrupt or outdated
// one is recomputed and listed), then computes the missing ones of the shard, one curve per
// job (each (dataset, start, seed) group's start model trained once, by its first curve), the
// largest datasets' first. For the whole
// plan writes DIR/learning-curves.json and DIR/learning-curves.md. Throws DataError before
// writing anything for an unknown strategy, fractions outside (0, 1], a missing label database
// or (without one) a dataset without per-timestep ground truth; Cancelled.
ExperimentRun runLearningCurves(const LearningCurvePlan &plan, const ProgressCallback &progress = {});

// A learning-curve cell file read back: Finished only when it parses, has its points and
// matches `schedule` (empty: any schedule), `warmStart`, the labels' `digest` and the audit
// share (negative: any; a cell without one has share 0).
StoredCell readCurveCell(const QString &path, const std::vector<int> &schedule, bool warmStart, const QString &digest,
                         double auditShare = -1.0);

// The cell ids of a learning-curve manifest ("<dataset>/learning-curve/<start>/<strategy>/seed<k>").
QStringList learningCurveCellIds(const QJsonObject &manifest);

// DIR/learning-curves.json and .md from the manifest and every cell (id -> cell). Returns the
// results.
QJsonObject writeLearningCurveResults(const QDir &out, const QJsonObject &manifest, const std::map<QString, QJsonObject> &cells);

} // namespace failurespot
