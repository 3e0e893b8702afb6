#pragma once

#include "columnsink.h"
#include "parquetmetadata.h"
#include "rlehybrid.h"

namespace failurespot::parquet {

// Where a parquet physical type's values go in ColumnValues.
ColumnValues::Kind valueKind(PhysicalType type);

// The values of one data page, handed to a ColumnSink one at a time as the page's levels ask
// for them: PLAIN values read where they lie in the page, or dictionary indices (one bit-width
// byte, then RLE/bit-packed) looked up in the chunk's dictionary. Nothing is decoded ahead.
class ValueCursor
{
public:
    enum class Result {
        Ok,
        PageEnds,              // PLAIN: the page holds fewer values than its levels promise
        NoBitWidth,            // dictionary: the page is empty where the bit width should be
        IndicesCutShort,       // dictionary: the indices end before the levels' values
        CorruptIndices,        // dictionary: a bit width above 32 or a run wider than it
        IndexBeyondDictionary, // dictionary: an index >= the dictionary's size
    };

    static ValueCursor plain(PhysicalType type, const uint8_t *data, size_t size);
    // `dictionary` must outlive the cursor.
    static ValueCursor fromDictionary(const ColumnValues &dictionary, const uint8_t *data, size_t size);

    // Hands the next value to `sink`.
    Result next(ColumnSink &sink);
    // Hands the next `count` values to `sink`, numbers in bulk (ColumnSink::values); stops at
    // the first that cannot be read.
    Result take(size_t count, ColumnSink &sink);
    // After IndexBeyondDictionary: the index read.
    uint32_t badIndex() const { return m_badIndex; }
    // The values handed out so far.
    size_t taken() const { return m_taken; }

private:
    Result nextPlain(ColumnSink &sink);
    Result nextFromDictionary(ColumnSink &sink);
    bool startIndices();
    template<typename T>
    Result gather(const std::vector<T> &dictionary, size_t count, ColumnSink &sink);
    template<typename T>
    Result copyPlain(size_t count, ColumnSink &sink);

    PhysicalType m_type = PhysicalType::Int32;
    const uint8_t *m_data = nullptr;
    size_t m_size = 0;
    size_t m_pos = 0; // PLAIN: the next value's byte (BOOLEAN: its bit)
    const ColumnValues *m_dictionary = nullptr;
    size_t m_dictionarySize = 0; // its valueCount(), asked once rather than per index
    RleHybridReader m_indices;
    bool m_indicesStarted = false;
    uint32_t m_badIndex = 0;
    size_t m_taken = 0;
};

} // namespace failurespot::parquet
