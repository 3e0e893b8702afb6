#include "chunkpagereader.h"

#include "compactreader.h"
#include "data/dataerror.h"

#include <algorithm>

namespace failurespot::parquet {

namespace {
// A page header is tens of bytes unless it carries large statistics: the first read takes this
// many, and a header that does not fit is read again in a window four times as large.
constexpr int64_t kHeaderWindow = 256;
} // namespace

ChunkPageReader::ChunkPageReader(const QString &file, const QString &column, int64_t start, int64_t size)
    : m_path(file), m_column(column), m_file(file), m_start(start), m_size(size)
{
    // Unbuffered: QFile's own 16 KB read buffer would be a third of what a LeRobot episode's
    // column costs, and every read here is a page or a header window anyway.
    if (!m_file.open(QIODevice::ReadOnly | QIODevice::Unbuffered))
        fail(QStringLiteral("cannot read: %1").arg(m_file.errorString()));
}

void ChunkPageReader::fail(const QString &message) const
{
    throw DataError(m_path, QString(), m_column, message);
}

void ChunkPageReader::readAt(int64_t chunkByte, uint8_t *into, int64_t bytes)
{
    if (!m_file.seek(m_start + chunkByte)
        || m_file.read(reinterpret_cast<char *>(into), qint64(bytes)) != qint64(bytes))
        fail(QStringLiteral("the file ends inside the column chunk"));
}

PageHeader ChunkPageReader::next(std::vector<uint8_t> &stored)
{
    const int64_t left = m_size - m_pos;
    PageHeader h;
    std::vector<uint8_t> window;
    for (int64_t size = std::min(left, kHeaderWindow);; size = std::min(left, size * 4)) {
        window.resize(size_t(size));
        readAt(m_pos, window.data(), size);
        try {
            h = decodePageHeader(window.data(), window.size());
            break;
        } catch (const CompactError &e) {
            if (size == left) // the whole rest of the chunk is not a header
                fail(QStringLiteral("page header at chunk byte %1 is malformed: %2").arg(m_pos).arg(e.message()));
        }
    }
    std::vector<uint8_t>().swap(window);
    m_pos += int64_t(h.headerSize);
    if (h.compressedSize < 0 || h.uncompressedSize < 0 || h.compressedSize > m_size - m_pos)
        fail(QStringLiteral("page of %1 bytes at chunk byte %2 runs past the end of the column chunk "
                            "(%3 bytes left): the file is truncated or corrupt")
                 .arg(h.compressedSize).arg(m_pos).arg(m_size - m_pos));
    std::vector<uint8_t>().swap(stored); // the previous page's bytes go before this page's come
    stored.resize(size_t(h.compressedSize));
    readAt(m_pos, stored.data(), h.compressedSize);
    m_pos += h.compressedSize;
    return h;
}

} // namespace failurespot::parquet
