#include "realisminterval.h"
#include "data/notanumber.h"

#include "experiment/learningcurvesummary.h"
#include "experiment/pairedstatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace failurespot {

namespace {

// The two-sided 95 % quantile of the normal distribution.
constexpr double kNormal95 = 1.959964;

} // namespace

bool RealismInterval::defined() const
{
    return !std::isnan(low) && !std::isnan(high);
}

bool RealismInterval::contains(double value) const
{
    return defined() && !std::isnan(value) && value >= low - 1e-12 && value <= high + 1e-12;
}

RealismInterval undefinedInterval()
{
    return {kNaN, kNaN};
}

RealismInterval seedInterval(const std::vector<double> &perSeed, double lowest, double highest)
{
    const std::vector<double> v = finiteValues(perSeed);
    if (v.size() < 2)
        return undefinedInterval();
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= double(v.size());
    const double half = confidenceHalfWidth(v);
    return {std::max(lowest, mean - half), std::min(highest, mean + half)};
}

RealismInterval bootstrapInterval(double value, const std::vector<double> &resampled, double lowest, double highest)
{
    const std::vector<double> v = finiteValues(resampled);
    if (std::isnan(value) || v.size() < 2)
        return undefinedInterval();
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= double(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - mean) * (x - mean);
    const double half = kNormal95 * std::sqrt(ss / double(v.size() - 1));
    return {std::max(lowest, value - half), std::min(highest, value + half)};
}

} // namespace failurespot
