#pragma once

#include "experimentmethods.h"

#include "data/progress.h"

#include <QJsonObject>
#include <QStringList>

namespace failurespot {

struct ExperimentPlan
{
    QStringList datasets;          // rollout files (or the pi0 JSON-lines folder)
    QString table = QStringLiteral("overall"); // overall, ablation, scaling or all
    QStringList methods;           // when not empty: only these of the table's methods
    int seeds = 3;
    QString outputDir;
    ExperimentOptions options;     // seed is set per cell
};

// One (dataset, method, seed) cell: what the runner stores in DIR/cells/ and DIR/scores/.
struct CellKey
{
    QString dataset;               // a short name: the policy, or the file's base name
    QString method;
    int seed = 0;
};

// The methods a table needs, scaling cells included ("FailureSpot-MLP p=0.2 b=0.05").
QStringList methodsForTable(const QString &table);

// Runs every missing cell (finished cells are read back, not recomputed), writes
// DIR/results.json (every number with mean, std and per-seed values), DIR/tables.md (the
// paper's Table 1 and Table 2 layouts) and DIR/scores/*.csv. Throws DataError, Cancelled.
QJsonObject runExperiments(const ExperimentPlan &plan, const ProgressCallback &progress = {});

QString datasetShortName(const RolloutDataset &dataset);

} // namespace failurespot
