#pragma once

#include "experiment/experimentmethods.h"

#include "data/datasetfingerprint.h" // datasetFingerprint: what identifies a dataset's cells

#include <QJsonObject>
#include <QStringList>

namespace failurespot {

// DIR/experiment.json: the configuration an experiment folder's cells were computed with, so a
// rerun, a shard running beside and `experiment merge` can tell whether cells belong together.
// {"kind": "tables" | "learning-curve", "datasets": [{"name", "fingerprint", "trajectories",
// "path"}], "options": {...}, "seeds", and the kind's own plan fields ("table", "methods",
// "features"; "strategies", "starts", "round_fraction", ...), "threads_per_job"}.

// The options that change a cell's numbers (the seed and the cancel flag excluded).
QJsonObject experimentOptionsJson(const ExperimentOptions &options);

// Fields recorded but not compared: they differ between machines or only move the last bits.
const QStringList &manifestInformationalFields();      // "threads_per_job", "written_by"
const QStringList &manifestDatasetInformationalFields(); // "path"

// One line per difference ("seeds: 3 in A, 5 in B"; "dataset pi0: fingerprint 1a2b... in A,
// 3c4d... in B"), comparing everything but the informational fields. Empty when they match.
QStringList manifestDifferences(const QJsonObject &a, const QJsonObject &b, const QString &nameA, const QString &nameB);

// What a rerun or a shard must agree on with the folder's cells: the kind, the options and
// the fingerprint of every dataset both name (a folder may gain methods, seeds or datasets).
QStringList cellCompatibilityDifferences(const QJsonObject &folder, const QJsonObject &plan);

// Reads DIR/experiment.json: empty when there is none. Throws DataError naming the file when
// it is not a JSON object.
QJsonObject readManifest(const QString &dir);

// Refuses (DataError naming the folder and the differences) when DIR already holds cells of an
// incompatible configuration, otherwise writes `manifest` there through a temporary file.
void claimExperimentFolder(const QString &dir, const QJsonObject &manifest);

} // namespace failurespot
