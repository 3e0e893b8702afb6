#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <vector>

namespace failurespot::parquet {

// One column of one row group as the reader hands it out, whatever the file's encoding: the
// values of every row in one typed array, and where each row's values begin. A scalar column
// has one value per row; a list (or fixed-size list) column has the row's elements. Nulls: a
// null scalar or a null element keeps a zero placeholder value marked in `nullValue`; a null list
// has no values and is marked in `nullRow`. Both masks stay empty when the column has no nulls.
struct ColumnValues
{
    enum class Kind { Int, Float, Double, Bytes };
    Kind kind = Kind::Int;     // INT32, INT64 and BOOLEAN are Int
    QString typeName;          // the parquet type, for errors: "FLOAT", "BYTE_ARRAY", ...
    std::vector<int64_t> ints;
    std::vector<float> floats;
    std::vector<double> doubles;
    std::vector<QByteArray> bytes;
    std::vector<int64_t> offsets{0}; // rows + 1 entries: row r holds [offsets[r], offsets[r + 1])
    std::vector<uint8_t> nullRow;
    std::vector<uint8_t> nullValue;

    int64_t rows() const { return int64_t(offsets.size()) - 1; }
    int64_t rowLength(int64_t row) const { return offsets[size_t(row) + 1] - offsets[size_t(row)]; }
    size_t valueCount() const;
    bool isNumeric() const { return kind != Kind::Bytes; }
    bool isNull(int64_t row) const { return !nullRow.empty() && nullRow[size_t(row)]; }
    bool isNullValue(size_t value) const { return !nullValue.empty() && nullValue[value]; }
    // Value i of a numeric column as double (placeholders read as 0).
    double number(size_t i) const;
};

} // namespace failurespot::parquet
