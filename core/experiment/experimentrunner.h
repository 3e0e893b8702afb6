#pragma once

#include "experiment/experimentmethods.h"
#include "experiment/paralleljobs.h"
#include "experiment/shardspec.h"

#include "data/progress.h"

#include <QDir>
#include <QJsonArray>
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
    std::vector<FeatureSource> features{FeatureSource::Policy};
    // When set: the LeRobot per-frame column every dataset opens with as its policy features
    // (`--features COLUMN`); empty for the datasets' own features.
    QString featureColumn;
    QString table = QStringLiteral("overall"); // overall, ablation, scaling or all
    QStringList methods;           // when not empty: only these of the table's methods
    int seeds = 3;
    QString outputDir;
    ExperimentOptions options;     // seed is set per cell
    JobOptions jobs;               // cells at a time and threads per cell
    ShardSpec shard;               // compute only this shard's cells (the whole by default)
};

// What a run did. `results` is empty for a shard of several: its cells are written and
// `experiment merge` (or a run without --shard) builds the results.
struct ExperimentRun
{
    QJsonObject results;
    int computed = 0;               // cells trained and written by this run
    int kept = 0;                   // finished cells read back
    int otherShards = 0;            // missing cells left to the other shards
    QStringList corrupt;            // "<path>: <why>" of cell files that were recomputed
    QStringList loading;            // "<dataset>: N s" per dataset this run loaded
};

// The methods a table needs, scaling cells included ("FailureSpot-MLP p=0.2 b=0.05").
QStringList methodsForTable(const QString &table);

// Runs every missing cell of the plan's shard, `plan.jobs.jobs` at a time (finished cells are
// read back, not recomputed; a corrupt one is recomputed and listed), after recording the
// configuration in DIR/experiment.json (refused when the folder holds cells of another
// configuration). For the whole plan it then writes DIR/results.json (every number with mean,
// std and per-seed values) and DIR/tables.md (the paper's Table 1 and Table 2 layouts); every
// computed cell writes DIR/scores/.../seed<k>.csv. A cell's numbers depend on its seed and
// `plan.jobs.threadsPerJob`, never on the number of jobs or the shard. Progress returning
// false starts no new cell (set options.cancel as well to stop the running ones). Throws
// DataError, Cancelled.
ExperimentRun runExperiments(const ExperimentPlan &plan, const ProgressCallback &progress = {});

// DIR/results.json and DIR/tables.md from the cells (dataset -> method -> seed -> cell), the
// datasets in `order`. Returns the results.
QJsonObject writeExperimentResults(const QDir &out, const QJsonObject &cellsByDataset, const QJsonArray &order, int seeds,
                                   const QString &table);

// The file's base name (a folder's name for a folder, the files' base names joined by '+' for a
// list, "pi0-real" for the pi0 JSON-lines data), or the policy when there is none.
QString datasetShortName(const RolloutDataset &dataset);
// The name of a dataset's cells and table columns: the short name, with " (signals)" appended
// when the methods read the signals (so cells of the two never mix in one output folder).
QString experimentDatasetName(const RolloutDataset &dataset, FeatureSource features);

} // namespace failurespot
