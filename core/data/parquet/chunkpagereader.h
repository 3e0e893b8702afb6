#pragma once

#include "parquetmetadata.h"

#include <QFile>
#include <QString>

#include <vector>

namespace failurespot::parquet {

// The pages of one column chunk, read from the file a page at a time, so that only the page
// being decoded is in memory in its stored form: a LeRobot `action` chunk's dictionary page is
// about as large as the column itself, and holding it while the data page inflates (as reading
// the whole chunk at once does) would double what a read costs. Errors are DataError naming the
// file and the column.
class ChunkPageReader
{
public:
    // The chunk is the `size` bytes at `start` (checked against the file by the caller).
    ChunkPageReader(const QString &file, const QString &column, int64_t start, int64_t size);

    bool atEnd() const { return m_pos >= m_size; }
    // The chunk byte the next page's header begins at.
    int64_t position() const { return m_pos; }
    // The next page's header, its stored (possibly compressed) bytes in `stored`.
    PageHeader next(std::vector<uint8_t> &stored);

private:
    void readAt(int64_t chunkByte, uint8_t *into, int64_t bytes);
    [[noreturn]] void fail(const QString &message) const;

    const QString &m_path;
    const QString &m_column;
    QFile m_file;
    int64_t m_start = 0;
    int64_t m_size = 0;
    int64_t m_pos = 0;
};

} // namespace failurespot::parquet
