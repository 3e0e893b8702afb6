#include "columnchunkdecoder.h"

#include "columnvaluesbuilder.h"
#include "data/dataerror.h"
#include "parquetcodec.h"
#include "parquetfeatures.h"
#include "rlehybrid.h"
#include "valuecursor.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace failurespot::parquet {

namespace {

// No writer nests a field this deep (pyarrow's deepest LeRobot column, list<float>, has three
// levels): a footer claiming more is refused before any page of it is read.
constexpr int kMaxLevel = 255;

// A page's repetition or definition levels, read one at a time.
struct LevelStream
{
    const char *what = "";
    int maxLevel = 0;
    RleHybridReader reader;
};

class ChunkDecoder
{
public:
    ChunkDecoder(const QString &file, const LeafColumn &leaf, const ColumnChunk &chunk, ColumnSink &sink)
        : m_file(file), m_leaf(leaf), m_chunk(chunk), m_sink(sink)
    {
        for (const auto &[level, what] : {std::pair{leaf.maxRepetition, "repetition"}, std::pair{leaf.maxDefinition, "definition"}})
            if (level > kMaxLevel)
                unsupported(QStringLiteral("%1 levels above %2 (here %3)").arg(QLatin1String(what)).arg(kMaxLevel).arg(level));
    }

    void run(ChunkPageReader &pages, int64_t rows);

private:
    [[noreturn]] void fail(const QString &message) const
    {
        throw DataError(m_file, QString(), m_leaf.name, message);
    }
    [[noreturn]] void unsupported(const QString &feature) const
    {
        throw unsupportedFeature(m_file, m_leaf.name, feature);
    }

    std::vector<uint8_t> inflate(const uint8_t *data, size_t size, size_t rawSize);
    void readDictionaryPage(const PageHeader &h, std::vector<uint8_t> stored);
    void readDataPage(const PageHeader &h, std::vector<uint8_t> stored);
    LevelStream levels(const uint8_t *data, size_t size, int maxLevel, const char *what) const;
    size_t prefixedLevelsSize(const uint8_t *data, size_t size, int maxLevel, const char *what) const;
    ValueCursor values(Encoding encoding, const uint8_t *data, size_t size) const;
    inline uint32_t nextLevel(LevelStream &levels, size_t slot, size_t slots) const;
    [[noreturn]] void failLevel(const LevelStream &levels, uint32_t level, size_t slot, size_t slots) const;
    void walkSlots(size_t slots, LevelStream &repetitions, LevelStream &definitions, ValueCursor &values);
    [[noreturn]] void failValue(ValueCursor::Result result, const ValueCursor &values) const;

    const QString &m_file;
    const LeafColumn &m_leaf;
    const ColumnChunk &m_chunk;
    ColumnSink &m_sink;
    ColumnValues m_dictionary;
    bool m_hasDictionary = false;
    int64_t m_rows = 0;  // the row group's rows
    int64_t m_begun = 0; // rows handed to the sink
    int64_t m_slots = 0;
};

std::vector<uint8_t> ChunkDecoder::inflate(const uint8_t *data, size_t size, size_t rawSize)
{
    try {
        return decompress(m_chunk.codec, data, size, rawSize);
    } catch (const CodecError &e) {
        if (e.unsupported)
            unsupported(e.message);
        fail(e.message);
    }
}

void ChunkDecoder::readDictionaryPage(const PageHeader &h, std::vector<uint8_t> stored)
{
    if (h.encoding != Encoding::Plain && h.encoding != Encoding::PlainDictionary)
        unsupported(QStringLiteral("dictionary page encoding %1").arg(encodingName(h.encoding)));
    std::vector<uint8_t> page = inflate(stored.data(), stored.size(), size_t(h.uncompressedSize));
    std::vector<uint8_t>().swap(stored);
    if (h.numValues < 0)
        fail(QStringLiteral("dictionary page of %1 values").arg(h.numValues));
    ColumnValuesBuilder dictionary;
    dictionary.begin(valueKind(m_leaf.type), physicalTypeName(m_leaf.type), 1);
    // Every value but a boolean takes at least a byte: a corrupt count reserves no more than that.
    dictionary.reserveValues(std::min(size_t(h.numValues), page.size()));
    dictionary.beginRow();
    ValueCursor plain = ValueCursor::plain(m_leaf.type, page.data(), page.size());
    if (plain.take(size_t(h.numValues), dictionary) != ValueCursor::Result::Ok)
        fail(QStringLiteral("dictionary page of %1 values ends after %2 of them").arg(h.numValues).arg(plain.taken()));
    m_dictionary = dictionary.take();
    m_hasDictionary = true;
}

LevelStream ChunkDecoder::levels(const uint8_t *data, size_t size, int maxLevel, const char *what) const
{
    LevelStream s;
    s.what = what;
    s.maxLevel = maxLevel;
    if (maxLevel > 0)
        s.reader = RleHybridReader(data, size, bitWidthFor(maxLevel));
    return s;
}

// The bytes a data page v1's length-prefixed levels take, prefix included.
size_t ChunkDecoder::prefixedLevelsSize(const uint8_t *data, size_t size, int maxLevel, const char *what) const
{
    if (maxLevel == 0)
        return 0;
    uint32_t length = 0;
    if (size < 4)
        fail(QStringLiteral("page ends inside its %1 levels").arg(QLatin1String(what)));
    std::memcpy(&length, data, 4);
    if (length > size - 4)
        fail(QStringLiteral("%1 levels run past the end of the page").arg(QLatin1String(what)));
    return 4 + size_t(length);
}

ValueCursor ChunkDecoder::values(Encoding encoding, const uint8_t *data, size_t size) const
{
    if (encoding == Encoding::Plain)
        return ValueCursor::plain(m_leaf.type, data, size);
    if (encoding != Encoding::RleDictionary && encoding != Encoding::PlainDictionary)
        unsupported(QStringLiteral("encoding %1").arg(encodingName(encoding)));
    if (!m_hasDictionary)
        fail(QStringLiteral("dictionary-encoded page without a dictionary page"));
    return ValueCursor::fromDictionary(m_dictionary, data, size);
}

void ChunkDecoder::readDataPage(const PageHeader &h, std::vector<uint8_t> stored)
{
    if (h.numValues < 0)
        fail(QStringLiteral("page with %1 values").arg(h.numValues));
    const size_t slots = size_t(h.numValues);
    const int maxRep = m_leaf.maxRepetition, maxDef = m_leaf.maxDefinition;
    if (h.type == PageType::DataPage) {
        if (maxRep > 0 && h.repetitionEncoding != Encoding::Rle)
            unsupported(QStringLiteral("%1 repetition levels").arg(encodingName(h.repetitionEncoding)));
        if (maxDef > 0 && h.definitionEncoding != Encoding::Rle)
            unsupported(QStringLiteral("%1 definition levels").arg(encodingName(h.definitionEncoding)));
        // Levels and values both lie in the compressed body: the stored bytes go once it is inflated.
        const std::vector<uint8_t> page = inflate(stored.data(), stored.size(), size_t(h.uncompressedSize));
        std::vector<uint8_t>().swap(stored);
        const uint8_t *p = page.data();
        const size_t repBytes = prefixedLevelsSize(p, page.size(), maxRep, "repetition");
        const size_t defBytes = prefixedLevelsSize(p + repBytes, page.size() - repBytes, maxDef, "definition");
        LevelStream rep = levels(p + 4, repBytes - 4 * (maxRep > 0), maxRep, "repetition");
        LevelStream def = levels(p + repBytes + 4, defBytes - 4 * (maxDef > 0), maxDef, "definition");
        ValueCursor cursor = values(h.encoding, p + repBytes + defBytes, page.size() - repBytes - defBytes);
        walkSlots(slots, rep, def, cursor);
        return;
    }
    // Data page v2: the levels are stored uncompressed before the values.
    const size_t levelBytes = size_t(h.repetitionBytes) + size_t(h.definitionBytes);
    if (h.repetitionBytes < 0 || h.definitionBytes < 0 || levelBytes > size_t(h.compressedSize)
        || levelBytes > size_t(h.uncompressedSize))
        fail(QStringLiteral("data page v2 levels (%1 bytes) exceed the page").arg(levelBytes));
    const uint8_t *data = stored.data();
    LevelStream rep = levels(data, size_t(h.repetitionBytes), maxRep, "repetition");
    LevelStream def = levels(data + h.repetitionBytes, size_t(h.definitionBytes), maxDef, "definition");
    const size_t storedValues = stored.size() - levelBytes;
    if (h.isCompressed && m_chunk.codec != Codec::Uncompressed) {
        const std::vector<uint8_t> page = inflate(data + levelBytes, storedValues, size_t(h.uncompressedSize) - levelBytes);
        ValueCursor cursor = values(h.encoding, page.data(), page.size());
        walkSlots(slots, rep, def, cursor);
    } else {
        ValueCursor cursor = values(h.encoding, data + levelBytes, storedValues);
        walkSlots(slots, rep, def, cursor);
    }
}

uint32_t ChunkDecoder::nextLevel(LevelStream &levels, size_t slot, size_t slots) const
{
    uint32_t level = 0;
    if (levels.reader.next(level) && level <= uint32_t(levels.maxLevel)) [[likely]]
        return level;
    failLevel(levels, level, slot, slots);
}

void ChunkDecoder::failLevel(const LevelStream &levels, uint32_t level, size_t slot, size_t slots) const
{
    if (levels.reader.status() == RleHybridReader::Status::Truncated)
        fail(QStringLiteral("%1 levels end after %2 of the page's %3 values").arg(QLatin1String(levels.what)).arg(slot).arg(slots));
    if (levels.reader.status() == RleHybridReader::Status::Corrupt)
        fail(QStringLiteral("%1 levels are corrupt").arg(QLatin1String(levels.what)));
    fail(QStringLiteral("%1 level %2 exceeds the column's maximum %3").arg(QLatin1String(levels.what)).arg(level).arg(levels.maxLevel));
}

void ChunkDecoder::failValue(ValueCursor::Result result, const ValueCursor &values) const
{
    switch (result) {
    case ValueCursor::Result::PageEnds:
        fail(QStringLiteral("page ends after %1 values, fewer than its levels promise").arg(values.taken()));
    case ValueCursor::Result::NoBitWidth:
        fail(QStringLiteral("dictionary-encoded page has no bit width"));
    case ValueCursor::Result::IndicesCutShort:
        fail(QStringLiteral("dictionary indices end after %1 values, fewer than the page's levels promise").arg(values.taken()));
    case ValueCursor::Result::CorruptIndices:
        fail(QStringLiteral("dictionary indices are corrupt (a bit width above 32 or a run value wider than it)"));
    case ValueCursor::Result::IndexBeyondDictionary:
        fail(QStringLiteral("dictionary index %1 is beyond the dictionary's %2 values").arg(values.badIndex()).arg(m_dictionary.valueCount()));
    case ValueCursor::Result::Ok: break;
    }
    fail(QStringLiteral("value %1 could not be read").arg(values.taken()));
}

// One slot per level pair: a value, a null, or a list boundary. A row begins at repetition 0;
// a list present but empty is one slot at definition repeatedDefinition - 1, a null list one
// below that; a null element or scalar one below the maximum. Consecutive present values go to
// the sink at once, before whatever comes next.
void ChunkDecoder::walkSlots(size_t slots, LevelStream &repetitions, LevelStream &definitions, ValueCursor &values)
{
    const int maxRep = m_leaf.maxRepetition, maxDef = m_leaf.maxDefinition;
    const int listDef = m_leaf.repeatedDefinition - 1;
    size_t pending = 0;
    auto handOver = [&] {
        if (pending == 0)
            return;
        if (const ValueCursor::Result r = values.take(pending, m_sink); r != ValueCursor::Result::Ok)
            failValue(r, values);
        pending = 0;
    };
    for (size_t i = 0; i < slots; ++i) {
        const uint32_t rep = maxRep > 0 ? nextLevel(repetitions, i, slots) : 0;
        const int def = maxDef > 0 ? int(nextLevel(definitions, i, slots)) : 0;
        const bool present = !(maxRep > 0 && def <= listDef) && def >= maxDef;
        if (rep == 0 || !present)
            handOver();
        if (rep == 0) {
            if (m_begun == m_rows)
                fail(QStringLiteral("holds more rows than its row group's %1").arg(m_rows));
            m_sink.beginRow();
            ++m_begun;
        } else if (m_begun == 0) {
            fail(QStringLiteral("first value continues a row that never began"));
        }
        if (present) {
            ++pending;
        } else if (maxRep > 0 && def <= listDef) {
            if (def < listDef)
                m_sink.nullRow();
        } else {
            m_sink.nullValue();
            if (maxRep == 0)
                m_sink.nullRow();
        }
    }
    handOver();
    m_slots += int64_t(slots);
}

void ChunkDecoder::run(ChunkPageReader &pages, int64_t rows)
{
    // Every row has at least one slot (an empty or null list is one), so a row group claiming
    // more rows than the chunk has values is corrupt (fuzz_parquet: a count near 2^63).
    if (rows < 0 || rows > m_chunk.numValues)
        fail(QStringLiteral("its row group claims %1 rows for %2 values").arg(rows).arg(m_chunk.numValues));
    m_rows = rows;
    m_sink.begin(valueKind(m_leaf.type), physicalTypeName(m_leaf.type), rows);
    std::vector<uint8_t> stored;
    while (m_slots < m_chunk.numValues) {
        if (pages.atEnd())
            fail(QStringLiteral("column chunk ends after %1 of its %2 values").arg(m_slots).arg(m_chunk.numValues));
        const PageHeader h = pages.next(stored);
        switch (h.type) {
        case PageType::DictionaryPage: readDictionaryPage(h, std::move(stored)); break;
        case PageType::DataPage:
        case PageType::DataPageV2: readDataPage(h, std::move(stored)); break;
        case PageType::IndexPage: break;
        default: unsupported(QStringLiteral("page type %1").arg(int(h.type)));
        }
        stored = std::vector<uint8_t>();
    }
    if (m_begun != rows)
        fail(QStringLiteral("holds %1 rows, its row group %2").arg(m_begun).arg(rows));
}

} // namespace

void decodeColumnChunk(const QString &file, const LeafColumn &leaf, const ColumnChunk &chunk, ChunkPageReader &pages,
                       int64_t rows, ColumnSink &sink)
{
    ChunkDecoder decoder(file, leaf, chunk, sink);
    decoder.run(pages, rows);
}

} // namespace failurespot::parquet
