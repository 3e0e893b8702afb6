#pragma once

#include <QJsonObject>
#include <QStringList>

namespace failurespot {

struct MergeReport
{
    QString kind;           // "tables" or "learning-curve"
    QJsonObject results;    // empty when cells are missing
    int cells = 0;          // cells the configuration names
    int copied = 0;         // cell files copied into the output folder
    QStringList missing;    // ids of cells no folder holds finished
    QStringList corrupt;    // "<path>: <why>", skipped
};

// Builds an experiment's results from the cells of one or more folders (shards' outputs, or
// one folder the shards shared). Every folder must hold DIR/experiment.json, and they must
// name the same configuration: otherwise a DataError names the folders and every difference.
// Each cell is taken from the first folder with a finished copy (a corrupt copy is listed and
// skipped) and copied, with its scores, into `outputDir` when that is another folder. With
// every cell present writes results.json and tables.md (tables) or learning-curves.json and
// .md (learning curves) there; with some missing writes no results and lists them.
MergeReport mergeExperiments(const QStringList &dirs, const QString &outputDir);

} // namespace failurespot
