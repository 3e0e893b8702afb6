#pragma once

#include <QJsonValue>

#include <cmath>
#include <limits>

namespace failurespot {

// "Not measured": the value a statistic takes when it cannot be computed (too few trajectories,
// one class only). One definition for every file, so unity batches do not see two.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON has no NaN or infinity: a statistic that is not finite is written as null.
inline QJsonValue finiteOrNull(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

} // namespace failurespot
