#include "lerobotcolumns.h"

#include "dataerror.h"

#include <cmath>

namespace failurespot {

namespace {

// Calls visit(values, firstRowInValues, rowsWanted, offsetInEpisode) for every row group that
// overlaps [first, first + count).
template<typename Visit>
void forRowGroups(const parquet::ColumnarFile &file, const QString &column, int64_t first, int64_t count,
                  const QString &episode, Visit visit)
{
    if (first < 0 || first + count > file.rowCount())
        throw DataError(file.path(), episode, column,
                        QStringLiteral("rows [%1, %2) lie outside the file's %3 rows").arg(first).arg(first + count).arg(file.rowCount()));
    if (!file.hasColumn(column))
        throw DataError(file.path(), episode, column,
                        QStringLiteral("no such column: info.json lists it as a feature, the data file has %1")
                            .arg(file.columnNames().join(QStringLiteral(", "))));
    int64_t groupStart = 0;
    for (int g = 0; g < file.rowGroupCount() && groupStart < first + count; ++g) {
        const int64_t rows = file.rowGroupRows(g);
        const int64_t begin = std::max(first, groupStart), end = std::min(first + count, groupStart + rows);
        if (begin < end) {
            const parquet::ColumnValues values = file.readColumn(column, g);
            visit(values, begin - groupStart, end - begin, begin - first);
        }
        groupStart += rows;
    }
}

void requireNumeric(const parquet::ColumnarFile &file, const parquet::ColumnValues &v, const QString &column,
                    const QString &episode)
{
    if (!v.isNumeric())
        throw DataError(file.path(), episode, column,
                        QStringLiteral("wrong type: %1, where info.json promises numbers").arg(v.typeName));
}

} // namespace

RowMatrixXf readEpisodeRows(const parquet::ColumnarFile &file, const QString &column, int64_t first,
                            int64_t count, int width, const QString &episode)
{
    RowMatrixXf out(count, width);
    forRowGroups(file, column, first, count, episode,
                 [&](const parquet::ColumnValues &v, int64_t from, int64_t rows, int64_t at) {
                     requireNumeric(file, v, column, episode);
                     for (int64_t r = 0; r < rows; ++r) {
                         const int64_t row = from + r;
                         if (v.isNull(row) || v.rowLength(row) != width)
                             throw DataError(file.path(), episode, column,
                                             QStringLiteral("frame %1 holds %2 values, info.json says %3")
                                                 .arg(at + r).arg(v.isNull(row) ? QStringLiteral("null") : QString::number(v.rowLength(row))).arg(width));
                         const size_t base = size_t(v.offsets[size_t(row)]);
                         for (int c = 0; c < width; ++c) {
                             if (v.isNullValue(base + size_t(c)))
                                 throw DataError(file.path(), episode, column,
                                                 QStringLiteral("frame %1, element %2 is null").arg(at + r).arg(c));
                             out(at + r, c) = v.kind == parquet::ColumnValues::Kind::Float ? v.floats[base + size_t(c)]
                                                                                           : float(v.number(base + size_t(c)));
                         }
                     }
                 });
    return out;
}

std::vector<double> readEpisodeScalars(const parquet::ColumnarFile &file, const QString &column,
                                       int64_t first, int64_t count, const QString &episode)
{
    std::vector<double> out(size_t(count), std::nan(""));
    forRowGroups(file, column, first, count, episode,
                 [&](const parquet::ColumnValues &v, int64_t from, int64_t rows, int64_t at) {
                     requireNumeric(file, v, column, episode);
                     for (int64_t r = 0; r < rows; ++r) {
                         const int64_t row = from + r;
                         if (!v.isNull(row) && v.rowLength(row) >= 1)
                             out[size_t(at + r)] = v.number(size_t(v.offsets[size_t(row)]));
                     }
                 });
    return out;
}

QByteArray readEpisodeBytes(const parquet::ColumnarFile &file, const QString &column, int64_t row,
                            const QString &episode)
{
    const QString leaf = file.hasColumn(column + QStringLiteral(".bytes")) || !file.hasColumn(column)
                             ? column + QStringLiteral(".bytes") : column;
    QByteArray bytes;
    forRowGroups(file, leaf, row, 1, episode, [&](const parquet::ColumnValues &v, int64_t from, int64_t, int64_t) {
        if (v.kind != parquet::ColumnValues::Kind::Bytes)
            throw DataError(file.path(), episode, column, QStringLiteral("wrong type: %1, an image column holds bytes").arg(v.typeName));
        if (v.isNull(from) || v.rowLength(from) != 1)
            throw DataError(file.path(), episode, column, QStringLiteral("frame %1 has no image bytes").arg(row));
        bytes = v.bytes[size_t(v.offsets[size_t(from)])];
    });
    return bytes;
}

} // namespace failurespot
