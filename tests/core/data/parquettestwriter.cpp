#include "parquettestwriter.h"

#include <QFile>

#include <snappy-c.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

namespace testparquet {

namespace {

// Thrift compact protocol, the writing half (the reader is core/data/parquet/compactreader).
class Compact
{
public:
    QByteArray bytes;

    void beginStruct() { m_last.push_back(0); }
    void endStruct()
    {
        bytes.append(char(0));
        m_last.pop_back();
    }
    void field(int id, int type)
    {
        const int delta = id - m_last.back();
        if (delta > 0 && delta <= 15) {
            bytes.append(char((delta << 4) | type));
        } else {
            bytes.append(char(type));
            varint(zigzag(id));
        }
        m_last.back() = id;
    }
    void i32(int id, int64_t v) { field(id, 5); varint(zigzag(v)); }
    void i64(int id, int64_t v) { field(id, 6); varint(zigzag(v)); }
    void boolean(int id, bool v) { field(id, v ? 1 : 2); }
    void binary(int id, const QByteArray &v) { field(id, 8); rawBinary(v); }
    void listHeader(int id, int64_t count, int elementType)
    {
        field(id, 9);
        if (count < 15) {
            bytes.append(char((count << 4) | elementType));
        } else {
            bytes.append(char(0xf0 | elementType));
            varint(uint64_t(count));
        }
    }
    void rawBinary(const QByteArray &v)
    {
        varint(uint64_t(v.size()));
        bytes.append(v);
    }
    void rawI32(int64_t v) { varint(zigzag(v)); }
    void varint(uint64_t v)
    {
        while (v >= 0x80) {
            bytes.append(char((v & 0x7f) | 0x80));
            v >>= 7;
        }
        bytes.append(char(v));
    }

private:
    static uint64_t zigzag(int64_t v) { return (uint64_t(v) << 1) ^ uint64_t(v >> 63); }
    std::vector<int> m_last;
};

int bitWidth(int maxValue)
{
    int w = 0;
    while ((1 << w) <= maxValue)
        ++w;
    return w;
}

// The RLE/bit-packed hybrid as writers produce it: runs where a value repeats for at least
// eight positions, bit-packed groups of eight elsewhere (the last group padded with zeros).
QByteArray hybrid(const std::vector<int> &values, int width)
{
    Compact out;
    const size_t valueBytes = size_t(width + 7) / 8;
    size_t i = 0;
    while (i < values.size()) {
        size_t run = 1;
        while (i + run < values.size() && values[i + run] == values[i])
            ++run;
        if (run >= 8) {
            out.varint(uint64_t(run) << 1);
            for (size_t b = 0; b < valueBytes; ++b)
                out.bytes.append(char((values[i] >> (8 * b)) & 0xff));
            i += run;
            continue;
        }
        // Bit-pack groups of eight until the next long run.
        size_t end = i;
        while (end < values.size()) {
            size_t r = 1;
            while (end + r < values.size() && values[end + r] == values[end])
                ++r;
            if (r >= 8)
                break;
            end += r;
        }
        // A group holds eight real values: only the last group of the stream may be padded.
        const size_t groups = (end - i + 7) / 8;
        end = std::min(values.size(), i + groups * 8);
        out.varint((uint64_t(groups) << 1) | 1);
        uint64_t buffer = 0;
        int bits = 0;
        for (size_t k = 0; k < groups * 8; ++k) {
            const uint64_t v = i + k < end ? uint64_t(values[i + k]) : 0;
            buffer |= v << bits;
            bits += width;
            while (bits >= 8) {
                out.bytes.append(char(buffer & 0xff));
                buffer >>= 8;
                bits -= 8;
            }
        }
        i = end;
    }
    return out.bytes;
}

QByteArray compress(Codec codec, const QByteArray &raw)
{
    switch (codec) {
    case Codec::Uncompressed:
        return raw;
    case Codec::Snappy: {
        size_t length = snappy_max_compressed_length(size_t(raw.size()));
        QByteArray out(qsizetype(length), Qt::Uninitialized);
        snappy_compress(raw.constData(), size_t(raw.size()), out.data(), &length);
        out.resize(qsizetype(length));
        return out;
    }
    case Codec::Zstd: {
        QByteArray out(qsizetype(ZSTD_compressBound(size_t(raw.size()))), Qt::Uninitialized);
        out.resize(qsizetype(ZSTD_compress(out.data(), size_t(out.size()), raw.constData(), size_t(raw.size()), 3)));
        return out;
    }
    case Codec::Gzip: {
        z_stream s{};
        deflateInit2(&s, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY); // 15 + 16: gzip wrapper
        QByteArray out(qsizetype(deflateBound(&s, uLong(raw.size()))), Qt::Uninitialized);
        s.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(raw.constData()));
        s.avail_in = uInt(raw.size());
        s.next_out = reinterpret_cast<Bytef *>(out.data());
        s.avail_out = uInt(out.size());
        deflate(&s, Z_FINISH);
        out.resize(qsizetype(s.total_out));
        deflateEnd(&s);
        return out;
    }
    default:
        throw std::logic_error("test writer: codec not written");
    }
}

template<typename T>
void appendRaw(QByteArray &out, T v)
{
    out.append(reinterpret_cast<const char *>(&v), sizeof(T));
}

// One leaf value in PLAIN encoding (booleans are packed by the caller).
void appendPlainValue(QByteArray &out, PhysicalType type, double number, const QByteArray &bytes)
{
    switch (type) {
    case PhysicalType::Int32: appendRaw(out, int32_t(number)); break;
    case PhysicalType::Int64: appendRaw(out, int64_t(number)); break;
    case PhysicalType::Float: appendRaw(out, float(number)); break;
    case PhysicalType::Double: appendRaw(out, number); break;
    case PhysicalType::ByteArray:
        appendRaw(out, uint32_t(bytes.size()));
        out.append(bytes);
        break;
    default: throw std::logic_error("test writer: type not written");
    }
}

struct Value
{
    double number = 0;
    QByteArray bytes;
    bool operator<(const Value &o) const { return number < o.number || (number == o.number && bytes < o.bytes); }
};

// The leaf slots of rows [first, last): levels and the present values.
struct Slots
{
    std::vector<int> definitions;
    std::vector<int> repetitions;
    std::vector<Value> values;
    int nulls = 0;
};

int maxDefinition(const Column &c)
{
    if (c.list && !c.group.isEmpty())
        throw std::logic_error("test writer: lists inside structs are not written");
    return c.list ? 3 : (c.optional ? 1 : 0) + (c.group.isEmpty() ? 0 : 1);
}

Slots slotsOf(const Column &c, int first, int last)
{
    Slots s;
    for (int r = first; r < last; ++r) {
        const bool nullRow = !c.nullRows.empty() && c.nullRows[size_t(r)];
        if (!c.list) {
            // A null field of a struct is one level below the field (the struct is present).
            s.definitions.push_back(nullRow ? maxDefinition(c) - 1 : maxDefinition(c));
            if (nullRow) {
                ++s.nulls;
                continue;
            }
            if (c.type == PhysicalType::ByteArray)
                s.values.push_back({0, c.bytes[size_t(r)]});
            else
                s.values.push_back({c.numbers[size_t(r)][0], {}});
            continue;
        }
        const bool bytes = c.type == PhysicalType::ByteArray;
        const size_t length = bytes ? c.byteLists[size_t(r)].size() : c.numbers[size_t(r)].size();
        if (nullRow || length == 0) { // list levels: 0 null list, 1 empty list
            s.definitions.push_back(nullRow ? 0 : 1);
            s.repetitions.push_back(0);
            s.nulls += nullRow;
            continue;
        }
        for (size_t e = 0; e < length; ++e) {
            const bool nullElement = !c.nullElements.empty() && c.nullElements[size_t(r)][e];
            s.definitions.push_back(nullElement ? 2 : 3);
            s.repetitions.push_back(e == 0 ? 0 : 1);
            if (nullElement)
                ++s.nulls;
            else if (bytes)
                s.values.push_back({0, c.byteLists[size_t(r)][e]});
            else
                s.values.push_back({c.numbers[size_t(r)][e], {}});
        }
    }
    return s;
}

QByteArray plainValues(PhysicalType type, const std::vector<Value> &values)
{
    QByteArray out;
    if (type == PhysicalType::Boolean) {
        out.resize(qsizetype((values.size() + 7) / 8), 0);
        for (size_t i = 0; i < values.size(); ++i)
            if (values[i].number != 0)
                out[qsizetype(i / 8)] = char(out[qsizetype(i / 8)] | (1 << (i % 8)));
        return out;
    }
    for (const Value &v : values)
        appendPlainValue(out, type, v.number, v.bytes);
    return out;
}

void pageHeader(Compact &h, int type, qsizetype raw, qsizetype stored)
{
    h.beginStruct();
    h.i32(1, type);
    h.i32(2, raw);
    h.i32(3, stored);
}

struct Chunk
{
    QByteArray bytes;
    int64_t numValues = 0;
    int64_t rawSize = 0;
    int64_t dictionaryOffset = -1; // relative to the chunk
    int64_t dataOffset = 0;
};

Chunk writeChunk(const Column &c, int first, int last, const Options &o)
{
    Chunk chunk;
    std::map<Value, int> dictionary;
    std::vector<Value> dictionaryOrder;
    const bool useDictionary = o.dictionary && c.type != PhysicalType::Boolean;
    if (useDictionary) {
        for (const Value &v : slotsOf(c, first, last).values) {
            if (dictionary.emplace(v, int(dictionaryOrder.size())).second)
                dictionaryOrder.push_back(v);
        }
        const QByteArray raw = plainValues(c.type, dictionaryOrder);
        const QByteArray stored = compress(o.codec, raw);
        Compact h;
        pageHeader(h, 2, raw.size(), stored.size());
        h.field(7, 12);
        h.beginStruct();
        h.i32(1, int64_t(dictionaryOrder.size()));
        h.i32(2, 0); // PLAIN (what pyarrow writes for a dictionary page)
        h.endStruct();
        h.endStruct();
        chunk.dictionaryOffset = 0;
        chunk.bytes += h.bytes + stored;
        chunk.rawSize += h.bytes.size() + raw.size();
    }
    chunk.dataOffset = chunk.bytes.size();
    const int maxDef = maxDefinition(c);
    const int maxRep = c.list ? 1 : 0;
    bool firstPage = true;
    for (int p = first; p < last; p += o.rowsPerPage) {
        const Slots s = slotsOf(c, p, std::min(last, p + o.rowsPerPage));
        QByteArray values;
        if (useDictionary) {
            std::vector<int> indices;
            for (const Value &v : s.values)
                indices.push_back(dictionary.at(v));
            const int width = bitWidth(int(dictionaryOrder.size()) - 1);
            values.append(char(width));
            values += hybrid(indices, width);
        } else {
            values = plainValues(c.type, s.values);
        }
        const QByteArray rep = maxRep ? hybrid(s.repetitions, bitWidth(maxRep)) : QByteArray();
        const QByteArray def = maxDef ? hybrid(s.definitions, bitWidth(maxDef)) : QByteArray();
        const int encoding = o.declaredEncoding >= 0 ? o.declaredEncoding : (useDictionary ? 8 : 0);
        Compact h;
        QByteArray raw, stored;
        if (!o.pageV2) {
            auto prefixed = [](const QByteArray &levels) {
                QByteArray out;
                appendRaw(out, uint32_t(levels.size()));
                return out + levels;
            };
            raw = (maxRep ? prefixed(rep) : QByteArray()) + (maxDef ? prefixed(def) : QByteArray()) + values;
            stored = compress(o.codec, raw);
            pageHeader(h, 0, raw.size(), o.pageSizeBeyondFile && firstPage ? 1 << 28 : stored.size());
            h.field(5, 12);
            h.beginStruct();
            h.i32(1, int64_t(s.definitions.size()));
            h.i32(2, encoding);
            h.i32(3, 3); // RLE
            h.i32(4, 3);
            h.endStruct();
        } else {
            const QByteArray body = compress(o.codec, values);
            raw = rep + def + values;
            stored = rep + def + body;
            pageHeader(h, 3, raw.size(), o.pageSizeBeyondFile && firstPage ? 1 << 28 : stored.size());
            h.field(8, 12);
            h.beginStruct();
            h.i32(1, int64_t(s.definitions.size()));
            h.i32(2, s.nulls);
            h.i32(3, std::min(last, p + o.rowsPerPage) - p);
            h.i32(4, encoding);
            h.i32(5, def.size());
            h.i32(6, rep.size());
            h.boolean(7, o.codec != Codec::Uncompressed);
            h.endStruct();
        }
        h.endStruct();
        chunk.bytes += h.bytes + stored;
        chunk.rawSize += h.bytes.size() + raw.size();
        chunk.numValues += int64_t(s.definitions.size());
        firstPage = false;
    }
    return chunk;
}

void schemaElement(Compact &m, const QString &name, int type, int repetition, int children, int converted)
{
    m.beginStruct();
    if (type >= 0)
        m.i32(1, type);
    if (repetition >= 0)
        m.i32(3, repetition);
    m.binary(4, name.toUtf8());
    if (children >= 0)
        m.i32(5, children);
    if (converted >= 0)
        m.i32(6, converted);
    m.endStruct();
}

// How many of columns[i...] are fields of the struct columns[i] begins (1 for a plain column).
int fieldsOfGroup(const std::vector<Column> &columns, size_t i)
{
    size_t end = i + 1;
    while (!columns[i].group.isEmpty() && end < columns.size() && columns[end].group == columns[i].group)
        ++end;
    return int(end - i);
}

bool startsGroup(const std::vector<Column> &columns, size_t i)
{
    return !columns[i].group.isEmpty() && (i == 0 || columns[i - 1].group != columns[i].group);
}

void writeSchema(Compact &m, const std::vector<Column> &columns, int nestFirstColumn)
{
    int elements = 1 + nestFirstColumn, fields = 0;
    for (size_t i = 0; i < columns.size(); ++i) {
        elements += (columns[i].list ? 3 : 1) + startsGroup(columns, i);
        fields += columns[i].group.isEmpty() || startsGroup(columns, i);
    }
    m.listHeader(2, elements, 12);
    schemaElement(m, QStringLiteral("schema"), -1, -1, fields, -1);
    for (size_t i = 0; i < columns.size(); ++i) {
        const Column &c = columns[i];
        const int type = int(c.type);
        for (int g = 0; g < (i == 0 ? nestFirstColumn : 0); ++g) // only the schema says so: the pages do not
            schemaElement(m, QStringLiteral("nest%1").arg(g), -1, 1, 1, -1);
        if (startsGroup(columns, i))
            schemaElement(m, c.group, -1, 1, fieldsOfGroup(columns, i), -1); // optional struct group
        if (!c.list) {
            schemaElement(m, c.name, type, c.optional ? 1 : 0, -1, c.type == PhysicalType::ByteArray ? 0 : -1);
            continue;
        }
        schemaElement(m, c.name, -1, 1, 1, 3); // optional group (LIST)
        schemaElement(m, QStringLiteral("list"), -1, 2, 1, -1);
        schemaElement(m, QStringLiteral("element"), type, 1, -1, -1);
    }
}

} // namespace

QByteArray writeParquet(const std::vector<Column> &columns, const Options &options)
{
    QByteArray file("PAR1");
    const int rows = columns.empty() ? 0 : columns.front().rows();
    Compact m;
    m.beginStruct();
    m.i32(1, 2);
    writeSchema(m, columns, options.nestFirstColumn);
    m.i64(3, rows);
    const int groups = rows == 0 ? 0 : (rows + options.rowsPerGroup - 1) / options.rowsPerGroup;
    m.listHeader(4, groups, 12);
    for (int g = 0; g < groups; ++g) {
        const int first = g * options.rowsPerGroup;
        const int last = std::min(rows, first + options.rowsPerGroup);
        m.beginStruct();
        m.listHeader(1, int64_t(columns.size()), 12);
        int64_t groupBytes = 0;
        for (const Column &c : columns) {
            const Chunk chunk = writeChunk(c, first, last, options);
            const int64_t start = file.size();
            file += chunk.bytes;
            groupBytes += chunk.bytes.size();
            const bool dictionary = chunk.dictionaryOffset >= 0;
            m.beginStruct();
            m.i64(2, start);
            m.field(3, 12);
            m.beginStruct();
            m.i32(1, options.chunkTypeDisagrees ? (int(c.type) == 5 ? 4 : 5) : int(c.type));
            m.listHeader(2, dictionary ? 2 : 1, 5);
            m.rawI32(dictionary ? 8 : 0);
            if (dictionary)
                m.rawI32(0);
            m.listHeader(3, (c.list ? 3 : 1) + !c.group.isEmpty(), 8);
            if (!c.group.isEmpty())
                m.rawBinary(c.group.toUtf8());
            m.rawBinary(c.name.toUtf8());
            if (c.list) {
                m.rawBinary("list");
                m.rawBinary("element");
            }
            m.i32(4, options.declaredCodec >= 0 ? options.declaredCodec : int(options.codec));
            m.i64(5, chunk.numValues);
            m.i64(6, chunk.rawSize);
            m.i64(7, chunk.bytes.size());
            m.i64(9, start + chunk.dataOffset);
            if (dictionary)
                m.i64(11, start + chunk.dictionaryOffset);
            m.endStruct();
            m.endStruct();
        }
        m.i64(2, groupBytes);
        m.i64(3, last - first);
        m.endStruct();
    }
    m.binary(6, "failurespot test writer");
    m.endStruct();
    file += m.bytes;
    appendRaw(file, uint32_t(m.bytes.size()));
    file += "PAR1";
    return file;
}

void writeParquetFile(const QString &path, const std::vector<Column> &columns, const Options &options)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(writeParquet(columns, options)) < 0)
        throw std::runtime_error("test writer: cannot write " + path.toStdString());
}

Column scalarColumn(const QString &name, PhysicalType type, const std::vector<double> &values)
{
    Column c;
    c.name = name;
    c.type = type;
    for (double v : values)
        c.numbers.push_back({v});
    return c;
}

Column listColumn(const QString &name, PhysicalType type, const std::vector<std::vector<double>> &rows)
{
    Column c;
    c.name = name;
    c.type = type;
    c.list = true;
    c.numbers = rows;
    return c;
}

Column bytesColumn(const QString &name, const std::vector<QByteArray> &values)
{
    Column c;
    c.name = name;
    c.type = PhysicalType::ByteArray;
    c.bytes = values;
    return c;
}

} // namespace testparquet

namespace testparquet {

Column bytesListColumn(const QString &name, const std::vector<std::vector<QByteArray>> &rows)
{
    Column c;
    c.name = name;
    c.type = PhysicalType::ByteArray;
    c.list = true;
    c.byteLists = rows;
    return c;
}

std::vector<Column> imageStructColumns(const QString &name, const std::vector<QByteArray> &bytes,
                                       const std::vector<QByteArray> &paths)
{
    Column data = bytesColumn(QStringLiteral("bytes"), bytes);
    Column path = bytesColumn(QStringLiteral("path"), paths);
    for (Column *c : {&data, &path}) {
        c->group = name;
        c->optional = true;
    }
    for (const QByteArray &p : paths)
        path.nullRows.push_back(p.isEmpty());
    return {data, path};
}

} // namespace testparquet
