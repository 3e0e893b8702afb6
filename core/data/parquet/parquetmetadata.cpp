#include "parquetmetadata.h"

#include "compactreader.h"

namespace failurespot::parquet {

using Type = CompactReader::Type;

QString physicalTypeName(PhysicalType type)
{
    static const char *names[] = {"BOOLEAN", "INT32", "INT64", "INT96", "FLOAT", "DOUBLE",
                                  "BYTE_ARRAY", "FIXED_LEN_BYTE_ARRAY"};
    const int i = int(type);
    return i >= 0 && i < 8 ? QString::fromLatin1(names[i]) : QStringLiteral("type %1").arg(i);
}

QString codecName(Codec codec)
{
    static const char *names[] = {"UNCOMPRESSED", "SNAPPY", "GZIP", "LZO", "BROTLI", "LZ4", "ZSTD", "LZ4_RAW"};
    const int i = int(codec);
    return i >= 0 && i < 8 ? QString::fromLatin1(names[i]) : QStringLiteral("codec %1").arg(i);
}

QString encodingName(Encoding encoding)
{
    static const char *names[] = {"PLAIN", "GROUP_VAR_INT", "PLAIN_DICTIONARY", "RLE", "BIT_PACKED",
                                  "DELTA_BINARY_PACKED", "DELTA_LENGTH_BYTE_ARRAY",
                                  "DELTA_BYTE_ARRAY", "RLE_DICTIONARY", "BYTE_STREAM_SPLIT"};
    const int i = int(encoding);
    return i >= 0 && i < 10 ? QString::fromLatin1(names[i]) : QStringLiteral("encoding %1").arg(i);
}

namespace {

int32_t readI32(CompactReader &r)
{
    return int32_t(r.readInt());
}

SchemaElement readSchemaElement(CompactReader &r)
{
    SchemaElement e;
    r.readStruct([&](int id, Type type) {
        switch (id) {
        case 1: e.hasType = true; e.type = PhysicalType(readI32(r)); break;
        case 3: e.repetition = Repetition(readI32(r)); break;
        case 4: e.name = QString::fromUtf8(r.readBinary()); break;
        case 5: e.numChildren = readI32(r); break;
        default: r.skip(type);
        }
    });
    return e;
}

ColumnChunk readColumnMetaData(CompactReader &r, ColumnChunk c)
{
    r.readStruct([&](int id, Type type) {
        switch (id) {
        case 1: c.type = PhysicalType(readI32(r)); break;
        case 3: {
            Type element;
            const int64_t n = r.readListHeader(element);
            for (int64_t i = 0; i < n; ++i)
                c.path << QString::fromUtf8(r.readBinary());
            break;
        }
        case 4: c.codec = Codec(readI32(r)); break;
        case 5: c.numValues = r.readInt(); break;
        case 7: c.totalCompressedSize = r.readInt(); break;
        case 9: c.dataPageOffset = r.readInt(); break;
        case 11: c.dictionaryPageOffset = r.readInt(); break;
        default: r.skip(type);
        }
    });
    return c;
}

ColumnChunk readColumnChunk(CompactReader &r)
{
    ColumnChunk c;
    r.readStruct([&](int id, Type type) {
        if (id == 1) {
            r.readBinary();
            c.external = true;
        } else if (id == 3) {
            c = readColumnMetaData(r, c);
        } else {
            r.skip(type);
        }
    });
    return c;
}

template<typename Element>
void readList(CompactReader &r, Element element)
{
    Type elementType;
    const int64_t n = r.readListHeader(elementType);
    for (int64_t i = 0; i < n; ++i)
        element();
}

RowGroup readRowGroup(CompactReader &r)
{
    RowGroup g;
    r.readStruct([&](int id, Type type) {
        if (id == 1)
            readList(r, [&] { g.columns.push_back(readColumnChunk(r)); });
        else if (id == 3)
            g.numRows = r.readInt();
        else
            r.skip(type);
    });
    return g;
}

} // namespace

FileMetaData decodeFileMetaData(const uint8_t *data, size_t size)
{
    CompactReader r(data, size);
    FileMetaData m;
    r.readStruct([&](int id, Type type) {
        switch (id) {
        case 2: readList(r, [&] { m.schema.push_back(readSchemaElement(r)); }); break;
        case 3: m.numRows = r.readInt(); break;
        case 4: readList(r, [&] { m.rowGroups.push_back(readRowGroup(r)); }); break;
        case 6: m.createdBy = QString::fromUtf8(r.readBinary()); break;
        default: r.skip(type);
        }
    });
    return m;
}

PageHeader decodePageHeader(const uint8_t *data, size_t size)
{
    CompactReader r(data, size);
    PageHeader h;
    r.readStruct([&](int id, Type type) {
        switch (id) {
        case 1: h.type = PageType(readI32(r)); break;
        case 2: h.uncompressedSize = readI32(r); break;
        case 3: h.compressedSize = readI32(r); break;
        case 5: // DataPageHeader
            r.readStruct([&](int f, Type t) {
                switch (f) {
                case 1: h.numValues = readI32(r); break;
                case 2: h.encoding = Encoding(readI32(r)); break;
                case 3: h.definitionEncoding = Encoding(readI32(r)); break;
                case 4: h.repetitionEncoding = Encoding(readI32(r)); break;
                default: r.skip(t);
                }
            });
            break;
        case 7: // DictionaryPageHeader
            r.readStruct([&](int f, Type t) {
                if (f == 1)
                    h.numValues = readI32(r);
                else if (f == 2)
                    h.encoding = Encoding(readI32(r));
                else
                    r.skip(t);
            });
            break;
        case 8: // DataPageHeaderV2
            r.readStruct([&](int f, Type t) {
                switch (f) {
                case 1: h.numValues = readI32(r); break;
                case 2: h.numNulls = readI32(r); break;
                case 3: h.numRows = readI32(r); break;
                case 4: h.encoding = Encoding(readI32(r)); break;
                case 5: h.definitionBytes = readI32(r); break;
                case 6: h.repetitionBytes = readI32(r); break;
                case 7: h.isCompressed = r.readBool(t); break;
                default: r.skip(t);
                }
            });
            break;
        default: r.skip(type);
        }
    });
    h.headerSize = r.position();
    return h;
}

} // namespace failurespot::parquet
