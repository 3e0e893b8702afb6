#pragma once

#include "experiment/experimentmethods.h"

#include <QDir>
#include <QJsonObject>
#include <QString>

namespace failurespot {

// One (dataset, method, seed) cell of the tables: DIR/cells/<dataset>/<method slug>/seed<k>.json
// and, for an applicable method, DIR/scores/<dataset>/<method slug>/seed<k>.csv.
struct TableCell
{
    QString dataset;   // experimentDatasetName
    QString method;    // as the tables spell it ("FailureSpot-MLP p=0.2 b=0.05" for scaling)
    int seed = 0;

    // The cell's identity, which its shard is hashed from: its path under cells/ without ".json".
    QString id() const;
    QString cellPath(const QDir &out) const;
};

// The method's folder name: lower case, every character but letters, digits, '.' and '='
// replaced by '-'.
QString methodSlug(const QString &method);

// What a cell file holds, read back without recomputing it.
enum class CellState { Missing, Finished, Corrupt };
struct StoredCell
{
    CellState state = CellState::Missing;
    QJsonObject cell;
    QString problem; // for a corrupt cell: why ("not JSON: ...", "no 'applicable' field")
};
// Any cell file: Missing, Corrupt when it cannot be read or is not a JSON object, else Finished.
StoredCell readCellFile(const QString &path);
// A table cell: also Corrupt without its "applicable" field.
StoredCell readTableCell(const QString &path);

// Computes one cell on loaded data: trains and scores the method (data scaling cells on their
// own split), evaluates it with the seen-success band, writes its scores CSV and the cell file
// (both through temporary files renamed into place). Returns the cell. Throws DataError,
// Cancelled.
QJsonObject computeTableCell(const TableCell &cell, const DatasetArrays &data, const RolloutDataset &dataset,
                             const ExperimentOptions &options, const QDir &out);

} // namespace failurespot
