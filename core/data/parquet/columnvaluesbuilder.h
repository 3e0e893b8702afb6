#pragma once

#include "columnsink.h"

namespace failurespot::parquet {

// The ColumnSink that collects a row group into ColumnValues (columnvalues.h says how nulls
// are kept): what ColumnarFile::readColumn hands out.
class ColumnValuesBuilder : public ColumnSink
{
public:
    void begin(ColumnValues::Kind kind, const QString &typeName, int64_t rows) override;
    // Room for `count` values, when the caller knows how many come (a dictionary page).
    void reserveValues(size_t count);
    void beginRow() override;
    void nullRow() override;
    void nullValue() override;
    void value(int64_t v) override { appendPresent(m_values.ints, v); }
    void value(float v) override { appendPresent(m_values.floats, v); }
    void value(double v) override { appendPresent(m_values.doubles, v); }
    void value(QByteArray v) override { appendPresent(m_values.bytes, std::move(v)); }
    void values(const int64_t *v, size_t count) override { appendPresent(m_values.ints, v, count); }
    void values(const float *v, size_t count) override { appendPresent(m_values.floats, v, count); }
    void values(const double *v, size_t count) override { appendPresent(m_values.doubles, v, count); }

    // The values collected, with the last row closed.
    ColumnValues take();

private:
    template<typename T>
    void appendPresent(std::vector<T> &values, T v)
    {
        values.push_back(std::move(v));
        if (!m_values.nullValue.empty())
            m_values.nullValue.push_back(0);
    }

    template<typename T>
    void appendPresent(std::vector<T> &values, const T *v, size_t count)
    {
        values.insert(values.end(), v, v + count);
        if (!m_values.nullValue.empty())
            m_values.nullValue.resize(m_values.nullValue.size() + count, 0);
    }

    ColumnValues m_values;
};

} // namespace failurespot::parquet
