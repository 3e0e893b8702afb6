#pragma once

#include "labelexport.h"

#include "data/rolloutdataset.h"

#include <map>

namespace failurespot {

// One thing wrong with one row of an import. Rows count from 1: the first data row of a CSV
// file (the header is row 0), the first element of a JSON list, the first trajectory of a
// ground-truth file.
struct ImportProblem
{
    int row = 0;
    QString trajectory;
    QString field;
    QString message;

    QString text() const; // "row 3: trajectory 'demo_2': field 't_dev': ..."
};

struct ImportRow
{
    int row = 0;
    Annotation annotation;
    QString failureModeName{}; // the file's failure_mode_name: names the mode if it is new here
};

struct LabelImportOptions
{
    bool force = false;        // overwrite conflicting labels (never writes an invalid one)
    QString dataset;           // fingerprint for rows that name none (from --dataset)
    // The rollout file behind `dataset`, registered in the store only once every row is valid
    // (a rejected import leaves the database as it was). Not owned.
    const RolloutDataset *rollouts = nullptr;
    QString annotator;         // annotator for rows that name none
    bool dryRun = false;       // validate and count only
    // Failure modes (docs/labels.md "Failure modes"): a mode the database does not know joins
    // its taxonomy, unless strictModes (then the row is refused); modeMap (readModeMap) maps
    // foreign names onto existing ids first.
    bool strictModes = false;
    std::map<QString, QString> modeMap;
};

struct LabelImportResult
{
    int added = 0;
    int replaced = 0;
    int unchanged = 0;         // the stored label already equals the row's
    std::vector<ModeDefinition> newModes; // added to the taxonomy (dry run: would be)
    std::vector<ImportProblem> problems;

    bool ok() const { return problems.empty(); }
};

// Reads a CSV or JSON label file (docs/labels.md). Rows that cannot be read are added to
// `problems` and left out. Throws StoreError(Io or Validation) naming the file when the file as
// a whole cannot be read (missing, not CSV/JSON, no trajectory column).
std::vector<ImportRow> readLabelFile(const QString &file, LabelFormat format, std::vector<ImportProblem> &problems);

// The format a file name suggests: ".json" is JSON, everything else CSV.
LabelFormat labelFormatForFile(const QString &file);

// Validates every row against the store (dataset registered, trajectory known, the label
// valid, no conflict with a stored label of the same trajectory and annotator unless `force`,
// no two rows for one trajectory and annotator), then, only when nothing is wrong, writes them
// with their created/updated times. `problems` from reading are carried into the result, so a
// file with one unreadable row changes nothing either.
LabelImportResult importLabels(LabelStore &store, const std::vector<ImportRow> &rows, const LabelImportOptions &options,
                               std::vector<ImportProblem> problems = {});

// A simulated file's ground truth as annotations of `annotator` with source "simulated":
// failed -> failure at gt_t_dev; success with gt_t_dev >= 0 -> recovered (gt_t_dev, gt_t_rec);
// otherwise a clean success; failure_mode = gt_mode unless "none". Trajectories without ground
// truth are skipped (counted in `skipped`).
std::vector<ImportRow> groundTruthRows(const RolloutDataset &dataset, const QString &fingerprint, const QString &annotator,
                                       int *skipped = nullptr);

} // namespace failurespot
