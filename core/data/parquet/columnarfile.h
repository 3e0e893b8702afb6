#pragma once

#include "columnsink.h"
#include "columnvalues.h"

#include <QString>
#include <QStringList>

#include <memory>

namespace failurespot::parquet {

// A columnar data file read a column and a row group at a time: only the columns asked for are
// read from disk, and one row group of them is in memory at once. This is the whole interface
// the LeRobot reader uses, so a real Arrow/Parquet dependency can replace the hand-written
// decoder (ParquetFile) behind openColumnarFile the day Debian ships one. Errors are DataError
// naming the file and the column; what the decoder does not support reads "unsupported parquet
// feature X in F, column C".
class ColumnarFile
{
public:
    virtual ~ColumnarFile();

    virtual const QString &path() const = 0;
    // The top-level fields, in file order ("observation.state", "timestamp", ...).
    virtual QStringList columnNames() const = 0;
    // A top-level field, or a leaf of a struct field by its dotted path ("image.bytes").
    virtual bool hasColumn(const QString &name) const = 0;
    virtual int64_t rowCount() const = 0;
    virtual int rowGroupCount() const = 0;
    virtual int64_t rowGroupRows(int rowGroup) const = 0;
    // One row group of one column handed to `sink` row by row as it is decoded, for a caller
    // that puts the values somewhere of its own without a copy of the column in between.
    virtual void readColumnInto(const QString &name, int rowGroup, ColumnSink &sink) const = 0;

    // The same collected into ColumnValues.
    ColumnValues readColumn(const QString &name, int rowGroup) const;

    // Every row group of one column, appended in order: for small files and callers that
    // want the whole column.
    ColumnValues readWholeColumn(const QString &name) const;
};

// Opens a parquet file and reads its footer; throws DataError (bad magic, truncated footer,
// malformed metadata).
std::unique_ptr<ColumnarFile> openColumnarFile(const QString &path);

} // namespace failurespot::parquet
