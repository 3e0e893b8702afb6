#pragma once

#include <vector>

namespace failurespot {

// A statistic's 95 % interval in the realism report (docs/method.md, "Realism statistics",
// "Intervals"). Undefined (NaN ends) where there is no spread to estimate it from.
struct RealismInterval
{
    double low, high;

    bool defined() const;
    // low <= value <= high, with a slack of 1e-12 for the rounding of a mean computed twice.
    bool contains(double value) const;
};

RealismInterval undefinedInterval();

// Statistics 1 and 5: the t-interval of the mean over the seeds (replicates x seeds when
// pooled) where the value is defined: mean +- t(0.975, n - 1) s / sqrt(n), clipped to
// [lowest, highest] (an AUROC's [0, 1]: two seeds give t = 12.7). Undefined below two defined
// values.
RealismInterval seedInterval(const std::vector<double> &perSeed, double lowest, double highest);

// Statistics 2, 3, 4 and 6: the standard (normal) bootstrap interval
// value +- 1.96 sd(resampled), sd over the defined resamples (n - 1 denominator), clipped to
// [lowest, highest], the statistic's range. Undefined when value is NaN or fewer than two
// resamples are defined.
RealismInterval bootstrapInterval(double value, const std::vector<double> &resampled, double lowest, double highest);

} // namespace failurespot
