#pragma once

#include "parquetmetadata.h"

#include <QString>

#include <vector>

namespace failurespot::parquet {

// Decompresses one page body with the codec of its column chunk: UNCOMPRESSED, SNAPPY (libsnappy),
// GZIP (zlib) or ZSTD (libzstd). `expectedSize` is the page header's uncompressed size; a body
// that inflates to anything else is corrupt. Throws CodecError with a sentence for the user;
// UnsupportedCodec for the codecs pyarrow can write but LeRobot does not use (LZ4, BROTLI, LZO).
struct CodecError
{
    QString message;
    bool unsupported = false;
};

std::vector<uint8_t> decompress(Codec codec, const uint8_t *data, size_t size, size_t expectedSize);

} // namespace failurespot::parquet
