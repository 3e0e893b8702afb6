#pragma once

#include <QJsonValue>

#include <cmath>
#include <limits>

namespace failurespot {

// "Not measured": the value a statistic takes when it cannot be computed (too few trajectories,
// one class only). One definition for every file, so unity batches do not see two.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number for JSON files: null when NaN or infinite (JSON has neither). Here, below every
// layer that writes JSON (modes/, experiment/, ui/), so there is one.
inline QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

} // namespace failurespot
