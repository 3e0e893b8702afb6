#pragma once

#include "data/dataerror.h"

namespace failurespot::parquet {

// The one sentence for what this decoder leaves out (docs/data-format.md lists it):
// "unsupported parquet feature X in F, column C".
inline DataError unsupportedFeature(const QString &file, const QString &column, const QString &feature)
{
    return DataError::fromProblem(file, QString(),
                                  QStringLiteral("unsupported parquet feature %1 in %2, column %3")
                                      .arg(feature, file, column));
}

} // namespace failurespot::parquet
