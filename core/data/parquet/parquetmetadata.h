#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

namespace failurespot::parquet {

// The parts of the parquet footer and page headers (parquet.thrift) this reader uses. Numbers
// are the format's own enum values.
enum class PhysicalType : int { Boolean = 0, Int32 = 1, Int64 = 2, Int96 = 3, Float = 4, Double = 5,
                                ByteArray = 6, FixedLenByteArray = 7 };
enum class Repetition : int { Required = 0, Optional = 1, Repeated = 2 };
enum class Codec : int { Uncompressed = 0, Snappy = 1, Gzip = 2, Lzo = 3, Brotli = 4, Lz4 = 5,
                         Zstd = 6, Lz4Raw = 7 };
enum class Encoding : int { Plain = 0, PlainDictionary = 2, Rle = 3, BitPacked = 4,
                            DeltaBinaryPacked = 5, DeltaLengthByteArray = 6, DeltaByteArray = 7,
                            RleDictionary = 8, ByteStreamSplit = 9 };
enum class PageType : int { DataPage = 0, IndexPage = 1, DictionaryPage = 2, DataPageV2 = 3 };

QString physicalTypeName(PhysicalType type);
QString codecName(Codec codec);
QString encodingName(Encoding encoding);

struct SchemaElement
{
    QString name;
    bool hasType = false;      // leaves have a type, groups have children
    PhysicalType type = PhysicalType::Int32;
    Repetition repetition = Repetition::Required;
    int numChildren = 0;
};

struct ColumnChunk
{
    QStringList path;          // path_in_schema
    PhysicalType type = PhysicalType::Int32;
    Codec codec = Codec::Uncompressed;
    int64_t numValues = 0;
    int64_t dataPageOffset = -1;
    int64_t dictionaryPageOffset = -1;
    int64_t totalCompressedSize = 0;
    bool external = false;     // file_path set: the chunk lives in another file
};

struct RowGroup
{
    int64_t numRows = 0;
    std::vector<ColumnChunk> columns;
};

struct FileMetaData
{
    std::vector<SchemaElement> schema; // depth-first, the root first
    int64_t numRows = 0;
    std::vector<RowGroup> rowGroups;
    QString createdBy;
};

struct PageHeader
{
    PageType type = PageType::DataPage;
    int32_t uncompressedSize = 0;
    int32_t compressedSize = 0;
    int32_t numValues = 0;
    Encoding encoding = Encoding::Plain;
    Encoding definitionEncoding = Encoding::Rle; // v1 only
    Encoding repetitionEncoding = Encoding::Rle; // v1 only
    // v2 only: levels are stored uncompressed before the (possibly compressed) values.
    int32_t numNulls = 0;
    int32_t numRows = 0;
    int32_t definitionBytes = 0;
    int32_t repetitionBytes = 0;
    bool isCompressed = true;
    size_t headerSize = 0;     // bytes of the header itself
};

// Both throw CompactError on malformed bytes.
FileMetaData decodeFileMetaData(const uint8_t *data, size_t size);
PageHeader decodePageHeader(const uint8_t *data, size_t size);

} // namespace failurespot::parquet
