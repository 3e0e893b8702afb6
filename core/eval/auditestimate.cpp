#include "auditestimate.h"

#include "eval/auroc.h"
#include "eval/studentt.h"

#include <algorithm>
#include <random>

namespace failurespot {

namespace {

double pooledAuroc(const std::vector<Eigen::VectorXf> &scores, const std::vector<Eigen::VectorXf> &labels, const std::vector<size_t> &which)
{
    std::vector<double> s;
    std::vector<int> y;
    for (size_t k : which) {
        const Eigen::Index n = std::min(scores[k].size(), labels[k].size());
        for (Eigen::Index t = 0; t < n; ++t) {
            s.push_back(scores[k][t]);
            y.push_back(labels[k][t] >= 0.5f);
        }
    }
    return auroc(s, y);
}

// The expanded percentile bootstrap (Hesterberg 2015): the plain percentile interval is too
// narrow for small samples (it ignores that the spread is itself estimated), so the tails are
// taken at Phi(-sqrt(n / (n - 1)) t_{0.975, n - 1}) instead of 2.5 %: 0.4 % for 7 trajectories,
// 1.1 % for 12, 1.9 % for 30.
double expandedTail(int n)
{
    const int df = std::max(1, n - 1);
    const double t = studentT975(df);
    const double z = std::sqrt(double(n) / double(df)) * t;
    return 0.5 * std::erfc(z / std::sqrt(2.0));
}

} // namespace

Estimate auditTimestampAuroc(const std::vector<Eigen::VectorXf> &scores, const std::vector<Eigen::VectorXf> &labels, unsigned seed,
                             int resamples)
{
    Estimate e;
    const size_t n = std::min(scores.size(), labels.size());
    e.n = int(n);
    std::vector<size_t> all(n), failing, clean;
    for (size_t k = 0; k < n; ++k) {
        all[k] = k;
        (labels[k].size() > 0 && labels[k].maxCoeff() >= 0.5f ? failing : clean).push_back(k);
    }
    e.value = pooledAuroc(scores, labels, all);
    if (!e.defined() || int(n) < kMinimumAuditTrajectories || int(failing.size()) < kMinimumAuditPerClass ||
        int(clean.size()) < kMinimumAuditPerClass || resamples <= 0)
        return e;
    // Stratified: failing and clean trajectories are resampled within their own group, so every
    // resample has both classes and none is dropped (dropping the resamples without a failure
    // would condition on the few failures there are and narrow the interval).
    std::mt19937 rng(seed * 2654435761u + 97u);
    std::vector<double> values;
    std::vector<size_t> draw;
    for (int r = 0; r < resamples; ++r) {
        draw.clear();
        for (const std::vector<size_t> *group : {&failing, &clean})
            for (size_t k = 0; k < group->size(); ++k)
                draw.push_back((*group)[size_t(rng() % unsigned(group->size()))]);
        const double v = pooledAuroc(scores, labels, draw);
        if (std::isfinite(v))
            values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    const double tail = expandedTail(int(n));
    e.low = values[size_t(tail * double(values.size() - 1))];
    e.high = values[size_t(std::ceil((1.0 - tail) * double(values.size() - 1)))];
    return e;
}

Estimate wilsonInterval(int successes, int trials)
{
    Estimate e;
    e.n = trials;
    if (trials <= 0)
        return e;
    constexpr double z = 1.959963984540054;
    const double n = trials, p = double(successes) / n;
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
    e.value = p;
    e.low = std::max(0.0, centre - half);
    e.high = std::min(1.0, centre + half);
    return e;
}

AlarmQuality auditAlarmQuality(const std::vector<bool> &alarmed, const std::vector<bool> &failed)
{
    int alarms = 0, failures = 0, both = 0;
    for (size_t k = 0; k < std::min(alarmed.size(), failed.size()); ++k) {
        alarms += alarmed[k];
        failures += failed[k];
        both += alarmed[k] && failed[k];
    }
    return {wilsonInterval(both, alarms), wilsonInterval(both, failures)};
}

} // namespace failurespot
