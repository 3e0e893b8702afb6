#pragma once

#include "columnarfile.h"
#include "columnchunkdecoder.h"
#include "parquetmetadata.h"

#include <QHash>

namespace failurespot::parquet {

// The hand-written parquet decoder behind ColumnarFile: the footer is read at open (Thrift
// compact protocol, compactreader.h); a column chunk's bytes are read from disk only when that
// column of that row group is asked for. Top-level fields with one leaf are readable: scalars,
// lists and fixed-size lists (which parquet stores as lists) of the supported types.
class ParquetFile : public ColumnarFile
{
public:
    explicit ParquetFile(const QString &path);

    const QString &path() const override { return m_path; }
    QStringList columnNames() const override { return m_fieldNames; }
    bool hasColumn(const QString &name) const override { return m_fieldLeaves.contains(name); }
    int64_t rowCount() const override { return m_meta.numRows; }
    int rowGroupCount() const override { return int(m_meta.rowGroups.size()); }
    int64_t rowGroupRows(int rowGroup) const override;
    void readColumnInto(const QString &name, int rowGroup, ColumnSink &sink) const override;

    const FileMetaData &metaData() const { return m_meta; }

private:
    void readFooter();
    void walkSchema();
    const LeafColumn &leafOf(const QString &name) const;

    QString m_path;
    int64_t m_fileSize = 0;
    FileMetaData m_meta;
    QStringList m_fieldNames;
    std::vector<LeafColumn> m_leaves;
    QHash<QString, std::vector<int>> m_fieldLeaves; // top-level field -> its leaves
};

} // namespace failurespot::parquet
