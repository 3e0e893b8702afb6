#include "parquetfile.h"

#include "compactreader.h"
#include "data/dataerror.h"
#include "parquetfeatures.h"

#include <QFile>

#include <cstring>
#include <functional>
#include <utility>

namespace failurespot::parquet {

namespace {
constexpr char kMagic[] = "PAR1";
constexpr qint64 kMagicSize = 4;
} // namespace

ParquetFile::ParquetFile(const QString &path)
    : m_path(path)
{
    readFooter();
    walkSchema();
}

void ParquetFile::readFooter()
{
    QFile file(m_path);
    if (!file.open(QIODevice::ReadOnly))
        throw DataError(m_path, QString(), QString(), QStringLiteral("cannot open: %1").arg(file.errorString()));
    m_fileSize = file.size();
    const QByteArray head = file.read(kMagicSize);
    if (head != QByteArray(kMagic))
        throw DataError(m_path, QString(), QString(),
                        QStringLiteral("bad magic: the file does not begin with PAR1, so it is not a parquet file"));
    if (m_fileSize < 2 * kMagicSize + 4)
        throw DataError(m_path, QString(), QString(),
                        QStringLiteral("truncated footer: %1 bytes is too short for a parquet file").arg(m_fileSize));
    file.seek(m_fileSize - kMagicSize - 4);
    const QByteArray tail = file.read(kMagicSize + 4);
    if (tail.mid(4) != QByteArray(kMagic))
        throw DataError(m_path, QString(), QString(),
                        QStringLiteral("truncated footer: the file does not end with PAR1 (cut short while copying?)"));
    uint32_t footerSize = 0;
    std::memcpy(&footerSize, tail.constData(), 4);
    if (qint64(footerSize) > m_fileSize - 2 * kMagicSize - 4)
        throw DataError(m_path, QString(), QString(),
                        QStringLiteral("truncated footer: it claims %1 bytes in a file of %2").arg(footerSize).arg(m_fileSize));
    file.seek(m_fileSize - kMagicSize - 4 - footerSize);
    const QByteArray footer = file.read(footerSize);
    try {
        m_meta = decodeFileMetaData(reinterpret_cast<const uint8_t *>(footer.constData()), size_t(footer.size()));
    } catch (const CompactError &e) {
        throw DataError(m_path, QString(), QString(), QStringLiteral("malformed footer: %1").arg(e.message()));
    }
    if (m_meta.schema.empty())
        throw DataError(m_path, QString(), QString(), QStringLiteral("malformed footer: no schema"));
}

void ParquetFile::walkSchema()
{
    const auto &schema = m_meta.schema;
    size_t next = 1;
    // Depth-first over the flattened schema; each node adds to the levels of what lies below it.
    std::function<void(const QString &, QStringList, int, int, int)> visit =
        [&](const QString &field, QStringList path, int def, int rep, int repeatedDef) {
            if (next >= schema.size())
                throw DataError(m_path, QString(), QString(), QStringLiteral("malformed footer: schema ends early"));
            const SchemaElement &e = schema[next++];
            path << e.name;
            const QString top = field.isEmpty() ? e.name : field;
            if (e.repetition == Repetition::Optional)
                ++def;
            if (e.repetition == Repetition::Repeated) {
                ++def;
                ++rep;
                if (repeatedDef == 0)
                    repeatedDef = def;
            }
            if (field.isEmpty())
                m_fieldNames << top;
            if (e.numChildren <= 0 || e.hasType) {
                LeafColumn leaf{top, path, e.type, def, rep, repeatedDef, int(m_leaves.size())};
                m_fieldLeaves[top].push_back(leaf.index);
                // A struct's leaves are readable one by one under their dotted path.
                if (const QString dotted = path.join(u'.'); dotted != top && !dotted.startsWith(top + QStringLiteral(".list.")))
                    m_fieldLeaves[dotted].push_back(leaf.index);
                m_leaves.push_back(std::move(leaf));
                return;
            }
            for (int c = 0; c < e.numChildren; ++c)
                visit(top, path, def, rep, repeatedDef);
        };
    for (int c = 0; c < schema[0].numChildren; ++c)
        visit(QString(), QStringList(), 0, 0, 0);
    for (const RowGroup &g : m_meta.rowGroups) {
        if (g.columns.size() != m_leaves.size())
            throw DataError(m_path, QString(), QString(),
                            QStringLiteral("malformed footer: a row group has %1 column chunks for %2 columns")
                                .arg(g.columns.size()).arg(m_leaves.size()));
    }
}

int64_t ParquetFile::rowGroupRows(int rowGroup) const
{
    if (rowGroup < 0 || rowGroup >= rowGroupCount())
        throw DataError(m_path, QString(), QString(),
                        QStringLiteral("row group %1 is outside [0, %2)").arg(rowGroup).arg(rowGroupCount()));
    return m_meta.rowGroups[size_t(rowGroup)].numRows;
}

const LeafColumn &ParquetFile::leafOf(const QString &name) const
{
    const auto it = m_fieldLeaves.find(name);
    if (it == m_fieldLeaves.end())
        throw DataError(m_path, QString(), name,
                        QStringLiteral("no such column (the file has %1)").arg(m_fieldNames.join(QStringLiteral(", "))));
    if (it->size() != 1)
        throw unsupportedFeature(m_path, name, QStringLiteral("struct column with %1 leaves").arg(it->size()));
    const LeafColumn &leaf = m_leaves[size_t(it->front())];
    if (leaf.maxRepetition > 1)
        throw unsupportedFeature(m_path, name, QStringLiteral("nested lists"));
    switch (leaf.type) {
    case PhysicalType::Boolean:
    case PhysicalType::Int32:
    case PhysicalType::Int64:
    case PhysicalType::Float:
    case PhysicalType::Double:
    case PhysicalType::ByteArray:
        return leaf;
    default:
        throw unsupportedFeature(m_path, name, QStringLiteral("type %1").arg(physicalTypeName(leaf.type)));
    }
}

void ParquetFile::readColumnInto(const QString &name, int rowGroup, ColumnSink &sink) const
{
    const LeafColumn &leaf = leafOf(name);
    const int64_t rows = rowGroupRows(rowGroup);
    const ColumnChunk &chunk = m_meta.rowGroups[size_t(rowGroup)].columns[size_t(leaf.index)];
    if (chunk.external)
        throw unsupportedFeature(m_path, name, QStringLiteral("column chunk stored in another file"));
    if (chunk.type != leaf.type)
        throw DataError(m_path, QString(), name,
                        QStringLiteral("wrong type: the column chunk holds %1 but the schema says %2")
                            .arg(physicalTypeName(chunk.type), physicalTypeName(leaf.type)));
    int64_t start = chunk.dataPageOffset;
    if (chunk.dictionaryPageOffset > 0 && chunk.dictionaryPageOffset < start)
        start = chunk.dictionaryPageOffset;
    const int64_t dataEnd = m_fileSize - kMagicSize - 4;
    if (start < kMagicSize || chunk.totalCompressedSize < 0 || start + chunk.totalCompressedSize > dataEnd)
        throw DataError(m_path, QString(), name,
                        QStringLiteral("column chunk at byte %1 of %2 bytes runs past the end of the file (%3 bytes)")
                            .arg(start).arg(chunk.totalCompressedSize).arg(m_fileSize));
    ChunkPageReader pages(m_path, leaf.name, start, chunk.totalCompressedSize);
    decodeColumnChunk(m_path, leaf, chunk, pages, rows, sink);
}

} // namespace failurespot::parquet
