#include "columnvalues.h"

namespace failurespot::parquet {

size_t ColumnValues::valueCount() const
{
    switch (kind) {
    case Kind::Int: return ints.size();
    case Kind::Float: return floats.size();
    case Kind::Double: return doubles.size();
    case Kind::Bytes: return bytes.size();
    }
    return 0;
}

double ColumnValues::number(size_t i) const
{
    switch (kind) {
    case Kind::Int: return double(ints[i]);
    case Kind::Float: return double(floats[i]);
    case Kind::Double: return doubles[i];
    case Kind::Bytes: break;
    }
    return 0.0;
}

} // namespace failurespot::parquet
