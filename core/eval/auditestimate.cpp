#include "auditestimate.h"

#include "eval/auroc.h"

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

} // namespace

Estimate auditTimestampAuroc(const std::vector<Eigen::VectorXf> &scores, const std::vector<Eigen::VectorXf> &labels, unsigned seed,
                             int resamples)
{
    Estimate e;
    const size_t n = std::min(scores.size(), labels.size());
    e.n = int(n);
    std::vector<size_t> all(n);
    for (size_t k = 0; k < n; ++k)
        all[k] = k;
    e.value = pooledAuroc(scores, labels, all);
    if (!e.defined() || int(n) < kMinimumAuditTrajectories || resamples <= 0)
        return e;
    std::mt19937 rng(seed * 2654435761u + 97u);
    std::vector<double> values;
    std::vector<size_t> draw(n);
    for (int r = 0; r < resamples; ++r) {
        for (size_t &k : draw)
            k = size_t(rng() % unsigned(n));
        const double v = pooledAuroc(scores, labels, draw);
        if (std::isfinite(v))
            values.push_back(v);
    }
    if (values.size() < 20)
        return e;
    std::sort(values.begin(), values.end());
    e.low = values[size_t(0.025 * double(values.size() - 1))];
    e.high = values[size_t(std::ceil(0.975 * double(values.size() - 1)))];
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
