#include "columnvaluesbuilder.h"

#include <algorithm>
#include <utility>

namespace failurespot::parquet {

void ColumnValuesBuilder::begin(ColumnValues::Kind kind, const QString &typeName, int64_t rows)
{
    m_values = ColumnValues();
    m_values.kind = kind;
    m_values.typeName = typeName;
    m_values.offsets.clear();
    // A hint only: the offsets grow as rows come, so a row count read from a file never sizes an
    // allocation beyond what a real row group holds.
    constexpr int64_t kReservedRowsAtMost = int64_t(1) << 20;
    m_values.offsets.reserve(size_t(std::min(rows, kReservedRowsAtMost)) + 1);
}

void ColumnValuesBuilder::reserveValues(size_t count)
{
    switch (m_values.kind) {
    case ColumnValues::Kind::Int: m_values.ints.reserve(count); break;
    case ColumnValues::Kind::Float: m_values.floats.reserve(count); break;
    case ColumnValues::Kind::Double: m_values.doubles.reserve(count); break;
    case ColumnValues::Kind::Bytes: m_values.bytes.reserve(count); break;
    }
}

void ColumnValuesBuilder::beginRow()
{
    m_values.offsets.push_back(int64_t(m_values.valueCount()));
    if (!m_values.nullRow.empty())
        m_values.nullRow.push_back(0);
}

void ColumnValuesBuilder::nullRow()
{
    // The mask is made at the first null, so a column without nulls never holds one.
    if (m_values.nullRow.empty())
        m_values.nullRow.resize(m_values.offsets.size(), 0);
    m_values.nullRow.back() = 1;
}

void ColumnValuesBuilder::nullValue()
{
    if (m_values.nullValue.empty())
        m_values.nullValue.resize(m_values.valueCount(), 0);
    m_values.nullValue.push_back(1);
    switch (m_values.kind) { // the placeholder
    case ColumnValues::Kind::Int: m_values.ints.push_back(0); break;
    case ColumnValues::Kind::Float: m_values.floats.push_back(0.0f); break;
    case ColumnValues::Kind::Double: m_values.doubles.push_back(0.0); break;
    case ColumnValues::Kind::Bytes: m_values.bytes.emplace_back(); break;
    }
}

ColumnValues ColumnValuesBuilder::take()
{
    m_values.offsets.push_back(int64_t(m_values.valueCount()));
    return std::exchange(m_values, ColumnValues());
}

} // namespace failurespot::parquet
