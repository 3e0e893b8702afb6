#pragma once

#include "experiment/experimentmethods.h"

#include "data/progress.h"

#include <QJsonObject>
#include <QStringList>

namespace failurespot {

struct ExperimentPlan
{
    // One policy dataset each: a rollout file, a folder of rollout files or a comma-separated
    // list of them (one dataset, RolloutCollection), or the pi0 JSON-lines folder.
    QStringList datasets;
    // What the feature-based methods read; each choice runs every dataset once, the signals
    // under the name "<dataset> (signals)", so both sit side by side in the tables.
    std::vector<ExperimentFeatures> features{ExperimentFeatures::Policy};
    QString table = QStringLiteral("overall"); // overall, ablation, scaling or all
    QStringList methods;           // when not empty: only these of the table's methods
    int seeds = 3;
    QString outputDir;
    ExperimentOptions options;     // seed is set per cell
};

// One (dataset, method, seed) cell: what the runner stores in DIR/cells/ and DIR/scores/.
struct CellKey
{
    QString dataset;               // experimentDatasetName
    QString method;
    int seed = 0;
};

// The methods a table needs, scaling cells included ("FailureSpot-MLP p=0.2 b=0.05").
QStringList methodsForTable(const QString &table);

// Runs every missing cell (finished cells are read back, not recomputed), writes
// DIR/results.json (every number with mean, std and per-seed values), DIR/tables.md (the
// paper's Table 1 and Table 2 layouts) and DIR/scores/*.csv. Throws DataError, Cancelled.
QJsonObject runExperiments(const ExperimentPlan &plan, const ProgressCallback &progress = {});

// The file's base name (a folder's name for a folder, the files' base names joined by '+' for a
// list, "pi0-real" for the pi0 JSON-lines data), or the policy when there is none.
QString datasetShortName(const RolloutDataset &dataset);
// The name of a dataset's cells and table columns: the short name, with " (signals)" appended
// when the methods read the signals (so cells of the two never mix in one output folder).
QString experimentDatasetName(const RolloutDataset &dataset, ExperimentFeatures features);

} // namespace failurespot
