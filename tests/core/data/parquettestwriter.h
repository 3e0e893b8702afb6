#pragma once

#include "data/parquet/parquetmetadata.h"

#include <QByteArray>
#include <QString>

#include <vector>

// A small parquet writer for the tests only: it writes what the reader must understand (data
// pages v1 and v2, PLAIN or dictionary values, RLE/bit-packed levels, each codec, several row
// groups and pages, nulls, lists) and, on request, the broken or unsupported variants the
// reader must refuse by name. It is not a general writer: the data come in as plain vectors.
namespace testparquet {

using failurespot::parquet::Codec;
using failurespot::parquet::PhysicalType;

struct Column
{
    QString name;
    PhysicalType type = PhysicalType::Double;
    bool optional = false; // nulls allowed (rows listed in nullRows)
    bool list = false;     // a list<type> column (pyarrow's layout: group LIST / repeated list / element)
    // Non-empty: this scalar column is a field of the optional struct `group`, as the HuggingFace
    // Image feature's struct{bytes, path} is; consecutive columns naming one group form it.
    QString group;
    // Per row: its values (one for a scalar column). Numbers for the numeric types.
    std::vector<std::vector<double>> numbers;
    std::vector<QByteArray> bytes; // BYTE_ARRAY scalar columns, one per row
    std::vector<std::vector<QByteArray>> byteLists; // BYTE_ARRAY list columns (list<string>)
    std::vector<bool> nullRows;    // empty = no nulls
    std::vector<std::vector<bool>> nullElements; // list columns: per row, per element; empty = none

    int rows() const
    {
        if (type != PhysicalType::ByteArray)
            return int(numbers.size());
        return int(list ? byteLists.size() : bytes.size());
    }
};

struct Options
{
    Codec codec = Codec::Snappy;
    bool pageV2 = false;
    bool dictionary = false;
    int rowsPerGroup = 1 << 30;
    int rowsPerPage = 1 << 30;
    // Broken and unsupported variants, each aimed at one named error.
    bool pageSizeBeyondFile = false;        // the first page header claims more bytes than exist
    bool chunkTypeDisagrees = false;        // column metadata's type differs from the schema's
    int declaredEncoding = -1;              // >= 0: data pages claim this encoding (DELTA_... )
    int declaredCodec = -1;                 // >= 0: metadata claims this codec (LZ4, ...)
    int nestFirstColumn = 0;                // > 0: the first column sits in this many nested optional groups
};

QByteArray writeParquet(const std::vector<Column> &columns, const Options &options);
void writeParquetFile(const QString &path, const std::vector<Column> &columns, const Options &options);

// Convenience builders.
Column scalarColumn(const QString &name, PhysicalType type, const std::vector<double> &values);
Column listColumn(const QString &name, PhysicalType type, const std::vector<std::vector<double>> &rows);
Column bytesColumn(const QString &name, const std::vector<QByteArray> &values);
Column bytesListColumn(const QString &name, const std::vector<std::vector<QByteArray>> &rows);
// The HuggingFace Image feature as pyarrow writes it: struct<bytes: binary, path: string>, both
// fields optional; a null in `paths` (an empty QByteArray) is a null path, as for embedded bytes.
std::vector<Column> imageStructColumns(const QString &name, const std::vector<QByteArray> &bytes,
                                       const std::vector<QByteArray> &paths);

} // namespace testparquet
