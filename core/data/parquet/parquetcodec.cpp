#include "parquetcodec.h"

#include <snappy-c.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>

namespace failurespot::parquet {

namespace {

std::vector<uint8_t> inflateGzip(const uint8_t *data, size_t size, size_t expectedSize)
{
    std::vector<uint8_t> out(expectedSize);
    z_stream stream{};
    // 15 + 32: accept both the gzip wrapper (what parquet-mr and Arrow write) and plain zlib.
    if (inflateInit2(&stream, 15 + 32) != Z_OK)
        throw CodecError{QStringLiteral("zlib could not start")};
    stream.next_in = const_cast<Bytef *>(data);
    stream.avail_in = uInt(size);
    stream.next_out = out.data();
    stream.avail_out = uInt(out.size());
    const int rc = inflate(&stream, Z_FINISH);
    const size_t produced = stream.total_out;
    inflateEnd(&stream);
    if (rc != Z_STREAM_END || produced != expectedSize)
        throw CodecError{QStringLiteral("GZIP page does not inflate to its %1 bytes").arg(expectedSize)};
    return out;
}

} // namespace

std::vector<uint8_t> decompress(Codec codec, const uint8_t *data, size_t size, size_t expectedSize)
{
    switch (codec) {
    case Codec::Uncompressed:
        if (size != expectedSize)
            throw CodecError{QStringLiteral("uncompressed page holds %1 bytes, its header says %2")
                                 .arg(size).arg(expectedSize)};
        return std::vector<uint8_t>(data, data + size);
    case Codec::Snappy: {
        size_t length = 0;
        const char *in = reinterpret_cast<const char *>(data);
        if (snappy_uncompressed_length(in, size, &length) != SNAPPY_OK || length != expectedSize)
            throw CodecError{QStringLiteral("SNAPPY page does not inflate to its %1 bytes").arg(expectedSize)};
        std::vector<uint8_t> out(length);
        if (snappy_uncompress(in, size, reinterpret_cast<char *>(out.data()), &length) != SNAPPY_OK)
            throw CodecError{QStringLiteral("SNAPPY page is corrupt")};
        return out;
    }
    case Codec::Gzip:
        return inflateGzip(data, size, expectedSize);
    case Codec::Zstd: {
        std::vector<uint8_t> out(expectedSize);
        const size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
        if (ZSTD_isError(n) || n != expectedSize)
            throw CodecError{QStringLiteral("ZSTD page does not inflate to its %1 bytes").arg(expectedSize)};
        return out;
    }
    default:
        throw CodecError{QStringLiteral("compression %1").arg(codecName(codec)), true};
    }
}

} // namespace failurespot::parquet
