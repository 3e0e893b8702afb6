#pragma once

#include "columnvalues.h"

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <cstdint>

namespace failurespot::parquet {

// Receives one column of one row group row by row, as its pages are decoded, so that a caller
// can put the values where it wants them (a float matrix, say) without a copy of the whole
// column in between. The calls for a row group: begin, then per row beginRow followed by its
// values in order; a null element is nullValue, a null scalar is nullValue then nullRow, a null
// list is nullRow alone. Every value() of a row group has the kind begin() announced. A sink
// may throw (DataError) to stop the read.
class ColumnSink
{
public:
    virtual ~ColumnSink() = default;

    // kind: where the values go (INT32, INT64 and BOOLEAN are Int); typeName: the parquet type,
    // for errors; rows: the row group's rows, all of which follow.
    virtual void begin(ColumnValues::Kind kind, const QString &typeName, int64_t rows) = 0;
    virtual void beginRow() = 0;
    virtual void nullRow() = 0;
    virtual void nullValue() = 0;
    virtual void value(int64_t v) = 0;
    virtual void value(float v) = 0;
    virtual void value(double v) = 0;
    virtual void value(QByteArray v) = 0;

    // `count` numbers at once, a run of present values of one row as a page hands them over: a
    // sink that can take them in bulk overrides these; by default they go one at a time.
    virtual void values(const int64_t *v, size_t count) { forEach(v, count); }
    virtual void values(const float *v, size_t count) { forEach(v, count); }
    virtual void values(const double *v, size_t count) { forEach(v, count); }

private:
    template<typename T>
    void forEach(const T *v, size_t count)
    {
        for (size_t i = 0; i < count; ++i)
            value(v[i]);
    }
};

} // namespace failurespot::parquet
