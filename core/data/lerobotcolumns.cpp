#include "lerobotcolumns.h"

#include "dataerror.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// Calls visit(rowGroup, firstRowInGroup, rowsWanted, offsetInEpisode) for every row group that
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
        if (begin < end)
            visit(g, begin - groupStart, end - begin, begin - first);
        groupStart += rows;
    }
}

void requireNumeric(const parquet::ColumnarFile &file, parquet::ColumnValues::Kind kind, const QString &typeName,
                    const QString &column, const QString &episode)
{
    if (kind == parquet::ColumnValues::Kind::Bytes)
        throw DataError(file.path(), episode, column,
                        QStringLiteral("wrong type: %1, where info.json promises numbers").arg(typeName));
}

// Puts the episode's rows of a fixed-width numeric column into a float matrix as the decoder
// hands them over, so no copy of the column is held beside the matrix. The matrix is allocated
// at the first row of the episode, once the pages before it are inflated and their stored bytes
// gone: what a read holds at its peak is the matrix, the dictionary and one inflated page.
class EpisodeRowsSink : public parquet::ColumnSink
{
public:
    EpisodeRowsSink(const parquet::ColumnarFile &file, const QString &column, const QString &episode, int width,
                    int64_t count, RowMatrixXf &out)
        : m_file(file), m_column(column), m_episode(episode), m_width(width), m_count(count), m_out(out)
    {
    }

    // The rows [from, from + rows) of the next row group are the episode's frames at, at + 1, ...
    void expectRows(int64_t from, int64_t rows, int64_t at)
    {
        m_from = from;
        m_rows = rows;
        m_at = at;
    }
    // After a row group: its last row is checked.
    void finish() { closeRow(); }

    void begin(parquet::ColumnValues::Kind kind, const QString &typeName, int64_t) override
    {
        requireNumeric(m_file, kind, typeName, m_column, m_episode);
        m_row = -1;
        m_inRange = false;
    }
    void beginRow() override
    {
        closeRow();
        ++m_row;
        m_inRange = m_row >= m_from && m_row < m_from + m_rows;
        if (m_inRange && m_out.rows() != m_count)
            m_out.resize(m_count, m_width);
        m_element = 0;
        m_null = false;
        m_firstNullElement = -1;
    }
    void nullRow() override { m_null = true; }
    void nullValue() override
    {
        if (m_firstNullElement < 0)
            m_firstNullElement = m_element;
        ++m_element;
    }
    void value(int64_t v) override { put(float(v)); }
    void value(float v) override { put(v); }
    void value(double v) override { put(float(v)); }
    void value(QByteArray) override { ++m_element; } // never called: begin() refuses a bytes column
    void values(const int64_t *v, size_t count) override { putAll(v, count); }
    void values(const float *v, size_t count) override { putAll(v, count); }
    void values(const double *v, size_t count) override { putAll(v, count); }

private:
    void put(float v)
    {
        if (m_inRange && m_element < m_width)
            m_out(m_at + m_row - m_from, m_element) = v;
        ++m_element;
    }
    // A row's values are contiguous in the row-major matrix; what lies past its width is only counted.
    template<typename T>
    void putAll(const T *v, size_t count)
    {
        if (m_inRange && m_element < m_width) {
            const int64_t fit = std::min<int64_t>(int64_t(count), m_width - m_element);
            float *row = m_out.row(m_at + m_row - m_from).data() + m_element;
            for (int64_t i = 0; i < fit; ++i)
                row[i] = float(v[i]);
        }
        m_element += int64_t(count);
    }
    void closeRow()
    {
        if (!m_inRange)
            return;
        m_inRange = false;
        const int64_t frame = m_at + m_row - m_from;
        if (m_null || m_element != m_width)
            throw DataError(m_file.path(), m_episode, m_column,
                            QStringLiteral("frame %1 holds %2 values, info.json says %3")
                                .arg(frame).arg(m_null ? QStringLiteral("null") : QString::number(m_element)).arg(m_width));
        if (m_firstNullElement >= 0)
            throw DataError(m_file.path(), m_episode, m_column,
                            QStringLiteral("frame %1, element %2 is null").arg(frame).arg(m_firstNullElement));
    }

    const parquet::ColumnarFile &m_file;
    const QString &m_column;
    const QString &m_episode;
    const int m_width;
    const int64_t m_count;
    RowMatrixXf &m_out;
    int64_t m_from = 0, m_rows = 0, m_at = 0;
    int64_t m_row = -1;
    bool m_inRange = false;
    int64_t m_element = 0;
    bool m_null = false;
    int64_t m_firstNullElement = -1;
};

} // namespace

RowMatrixXf readEpisodeRows(const parquet::ColumnarFile &file, const QString &column, int64_t first,
                            int64_t count, int width, const QString &episode)
{
    RowMatrixXf out(0, width);
    EpisodeRowsSink sink(file, column, episode, width, count, out);
    forRowGroups(file, column, first, count, episode, [&](int rowGroup, int64_t from, int64_t rows, int64_t at) {
        sink.expectRows(from, rows, at);
        file.readColumnInto(column, rowGroup, sink);
        sink.finish();
    });
    return out;
}

std::vector<double> readEpisodeScalars(const parquet::ColumnarFile &file, const QString &column,
                                       int64_t first, int64_t count, const QString &episode)
{
    std::vector<double> out(size_t(count), std::nan(""));
    forRowGroups(file, column, first, count, episode, [&](int rowGroup, int64_t from, int64_t rows, int64_t at) {
        const parquet::ColumnValues v = file.readColumn(column, rowGroup);
        requireNumeric(file, v.kind, v.typeName, column, episode);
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
    forRowGroups(file, leaf, row, 1, episode, [&](int rowGroup, int64_t from, int64_t, int64_t) {
        const parquet::ColumnValues v = file.readColumn(leaf, rowGroup);
        if (v.kind != parquet::ColumnValues::Kind::Bytes)
            throw DataError(file.path(), episode, column, QStringLiteral("wrong type: %1, an image column holds bytes").arg(v.typeName));
        if (v.isNull(from) || v.rowLength(from) != 1)
            throw DataError(file.path(), episode, column, QStringLiteral("frame %1 has no image bytes").arg(row));
        bytes = v.bytes[size_t(v.offsets[size_t(from)])];
    });
    return bytes;
}

} // namespace failurespot
