#pragma once

#include "columnvalues.h"
#include "parquetmetadata.h"

#include <vector>

namespace failurespot::parquet {

// Where a parquet physical type's values go in ColumnValues.
ColumnValues::Kind valueKind(PhysicalType type);

// PLAIN values of `type`: little-endian INT32/INT64/FLOAT/DOUBLE, BOOLEAN one bit each (LSB
// first), BYTE_ARRAY a 4-byte length before each value. Appends `count` values to `out`; false
// when the bytes end first.
bool appendPlain(PhysicalType type, const uint8_t *data, size_t size, size_t count, ColumnValues &out);

// Appends dictionary[index] for every index; false when an index is outside the dictionary.
bool appendFromDictionary(const ColumnValues &dictionary, const std::vector<int32_t> &indices,
                          ColumnValues &out);

// Appends value `i` of `from`, or a zero (empty bytes) when i is SIZE_MAX: the placeholder of a null.
void appendValueOrZero(const ColumnValues &from, size_t i, ColumnValues &out);

} // namespace failurespot::parquet
