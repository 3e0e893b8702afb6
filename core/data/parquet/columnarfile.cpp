#include "columnarfile.h"

#include "columnvaluesbuilder.h"
#include "parquetfile.h"

namespace failurespot::parquet {

ColumnarFile::~ColumnarFile() = default;

std::unique_ptr<ColumnarFile> openColumnarFile(const QString &path)
{
    return std::make_unique<ParquetFile>(path);
}

ColumnValues ColumnarFile::readColumn(const QString &name, int rowGroup) const
{
    ColumnValuesBuilder builder;
    readColumnInto(name, rowGroup, builder);
    return builder.take();
}

ColumnValues ColumnarFile::readWholeColumn(const QString &name) const
{
    ColumnValues all;
    for (int g = 0; g < rowGroupCount(); ++g) {
        ColumnValues part = readColumn(name, g);
        if (g == 0) {
            all = std::move(part);
            continue;
        }
        const int64_t base = all.offsets.back();
        const size_t values = all.valueCount();
        const int64_t rows = all.rows();
        for (size_t r = 1; r < part.offsets.size(); ++r)
            all.offsets.push_back(base + part.offsets[r]);
        // A mask present in only one part grows to cover both.
        if (!part.nullRow.empty() || !all.nullRow.empty()) {
            all.nullRow.resize(size_t(rows), 0);
            part.nullRow.resize(size_t(part.rows()), 0);
            all.nullRow.insert(all.nullRow.end(), part.nullRow.begin(), part.nullRow.end());
        }
        if (!part.nullValue.empty() || !all.nullValue.empty()) {
            all.nullValue.resize(values, 0);
            part.nullValue.resize(part.valueCount(), 0);
            all.nullValue.insert(all.nullValue.end(), part.nullValue.begin(), part.nullValue.end());
        }
        all.ints.insert(all.ints.end(), part.ints.begin(), part.ints.end());
        all.floats.insert(all.floats.end(), part.floats.begin(), part.floats.end());
        all.doubles.insert(all.doubles.end(), part.doubles.begin(), part.doubles.end());
        all.bytes.insert(all.bytes.end(), part.bytes.begin(), part.bytes.end());
    }
    return all;
}

} // namespace failurespot::parquet
