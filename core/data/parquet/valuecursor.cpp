#include "valuecursor.h"

#include <algorithm>
#include <cstring>

namespace failurespot::parquet {

namespace {

// Values handed to a sink at once: a stack buffer of 2 KB at most.
constexpr size_t kBatch = 256;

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

template<typename T>
ValueCursor::Result ValueCursor::gather(const std::vector<T> &dictionary, size_t count, ColumnSink &sink)
{
    if (!startIndices())
        return Result::NoBitWidth;
    T batch[kBatch];
    while (count > 0) {
        const size_t n = std::min(count, kBatch);
        for (size_t i = 0; i < n; ++i) {
            uint32_t index = 0;
            Result failed = Result::Ok;
            if (!m_indices.next(index))
                failed = m_indices.status() == RleHybridReader::Status::Truncated ? Result::IndicesCutShort
                                                                                  : Result::CorruptIndices;
            else if (size_t(index) >= m_dictionarySize)
                failed = Result::IndexBeyondDictionary;
            if (failed != Result::Ok) {
                m_badIndex = index;
                sink.values(batch, i);
                m_taken += i;
                return failed;
            }
            batch[i] = dictionary[index];
        }
        sink.values(batch, n);
        m_taken += n;
        count -= n;
    }
    return Result::Ok;
}

template<typename T>
ValueCursor::Result ValueCursor::copyPlain(size_t count, ColumnSink &sink)
{
    const size_t present = std::min(count, (m_size - m_pos) / sizeof(T));
    T batch[kBatch]; // a page's values need not be aligned: copied out in batches
    for (size_t done = 0; done < present;) {
        const size_t n = std::min(present - done, kBatch);
        std::memcpy(batch, m_data + m_pos, n * sizeof(T));
        sink.values(batch, n);
        m_pos += n * sizeof(T);
        m_taken += n;
        done += n;
    }
    return present == count ? Result::Ok : Result::PageEnds;
}

ValueCursor::Result ValueCursor::take(size_t count, ColumnSink &sink)
{
    if (m_dictionary) {
        switch (m_dictionary->kind) {
        case ColumnValues::Kind::Int: return gather(m_dictionary->ints, count, sink);
        case ColumnValues::Kind::Float: return gather(m_dictionary->floats, count, sink);
        case ColumnValues::Kind::Double: return gather(m_dictionary->doubles, count, sink);
        case ColumnValues::Kind::Bytes: break;
        }
    } else if (m_type == PhysicalType::Float) {
        return copyPlain<float>(count, sink);
    } else if (m_type == PhysicalType::Double) {
        return copyPlain<double>(count, sink);
    } else if (m_type == PhysicalType::Int64) {
        return copyPlain<int64_t>(count, sink);
    }
    for (size_t i = 0; i < count; ++i)
        if (const Result r = next(sink); r != Result::Ok)
            return r;
    return Result::Ok;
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

// The bit width is read at the first value: a page of nulls may have none.
bool ValueCursor::startIndices()
{
    if (!m_indicesStarted) {
        if (m_size < 1)
            return false;
        m_indices = RleHybridReader(m_data + 1, m_size - 1, m_data[0]);
        m_indicesStarted = true;
    }
    return true;
}

ValueCursor::Result ValueCursor::nextFromDictionary(ColumnSink &sink)
{
    if (!startIndices())
        return Result::NoBitWidth;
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
