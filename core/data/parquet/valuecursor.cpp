#include "valuecursor.h"

#include <cstring>

namespace failurespot::parquet {

namespace {

template<typename T>
T load(const uint8_t *data)
{
    T v;
    std::memcpy(&v, data, sizeof(T));
    return v;
}

// A little-endian value of a fixed-width type at `pos`, handed to the sink as `Handed`.
template<typename Stored, typename Handed = Stored>
ValueCursor::Result takeFixed(const uint8_t *data, size_t size, size_t &pos, ColumnSink &sink)
{
    if (size - pos < sizeof(Stored))
        return ValueCursor::Result::PageEnds;
    sink.value(Handed(load<Stored>(data + pos)));
    pos += sizeof(Stored);
    return ValueCursor::Result::Ok;
}

} // namespace

ColumnValues::Kind valueKind(PhysicalType type)
{
    switch (type) {
    case PhysicalType::Float: return ColumnValues::Kind::Float;
    case PhysicalType::Double: return ColumnValues::Kind::Double;
    case PhysicalType::ByteArray: return ColumnValues::Kind::Bytes;
    default: return ColumnValues::Kind::Int;
    }
}

ValueCursor ValueCursor::plain(PhysicalType type, const uint8_t *data, size_t size)
{
    ValueCursor c;
    c.m_type = type;
    c.m_data = data;
    c.m_size = size;
    return c;
}

ValueCursor ValueCursor::fromDictionary(const ColumnValues &dictionary, const uint8_t *data, size_t size)
{
    ValueCursor c;
    c.m_dictionary = &dictionary;
    c.m_dictionarySize = dictionary.valueCount();
    c.m_data = data;
    c.m_size = size;
    return c;
}

ValueCursor::Result ValueCursor::next(ColumnSink &sink)
{
    const Result r = m_dictionary ? nextFromDictionary(sink) : nextPlain(sink);
    m_taken += r == Result::Ok;
    return r;
}

ValueCursor::Result ValueCursor::nextPlain(ColumnSink &sink)
{
    switch (m_type) {
    case PhysicalType::Boolean: // one bit each, LSB first; m_pos counts bits
        if (m_pos / 8 >= m_size)
            return Result::PageEnds;
        sink.value(int64_t((m_data[m_pos / 8] >> (m_pos % 8)) & 1));
        ++m_pos;
        return Result::Ok;
    case PhysicalType::Int32: return takeFixed<int32_t, int64_t>(m_data, m_size, m_pos, sink);
    case PhysicalType::Int64: return takeFixed<int64_t>(m_data, m_size, m_pos, sink);
    case PhysicalType::Float: return takeFixed<float>(m_data, m_size, m_pos, sink);
    case PhysicalType::Double: return takeFixed<double>(m_data, m_size, m_pos, sink);
    case PhysicalType::ByteArray: { // a 4-byte length before each value
        const size_t left = m_size - m_pos;
        if (left < 4)
            return Result::PageEnds;
        const uint32_t length = load<uint32_t>(m_data + m_pos);
        if (length > left - 4)
            return Result::PageEnds;
        sink.value(QByteArray(reinterpret_cast<const char *>(m_data + m_pos + 4), qsizetype(length)));
        m_pos += 4 + size_t(length);
        return Result::Ok;
    }
    default:
        return Result::PageEnds; // the reader refuses other types before any page
    }
}

ValueCursor::Result ValueCursor::nextFromDictionary(ColumnSink &sink)
{
    if (!m_indicesStarted) { // the bit width is read at the first value: a page of nulls may have none
        if (m_size < 1)
            return Result::NoBitWidth;
        m_indices = RleHybridReader(m_data + 1, m_size - 1, m_data[0]);
        m_indicesStarted = true;
    }
    uint32_t index = 0;
    if (!m_indices.next(index))
        return m_indices.status() == RleHybridReader::Status::Truncated ? Result::IndicesCutShort : Result::CorruptIndices;
    const ColumnValues &d = *m_dictionary;
    if (size_t(index) >= m_dictionarySize) {
        m_badIndex = index;
        return Result::IndexBeyondDictionary;
    }
    switch (d.kind) {
    case ColumnValues::Kind::Int: sink.value(d.ints[index]); break;
    case ColumnValues::Kind::Float: sink.value(d.floats[index]); break;
    case ColumnValues::Kind::Double: sink.value(d.doubles[index]); break;
    case ColumnValues::Kind::Bytes: sink.value(d.bytes[index]); break;
    }
    return Result::Ok;
}

} // namespace failurespot::parquet
