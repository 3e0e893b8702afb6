#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace failurespot {

// Quality estimates from audit labels: trajectories drawn uniformly at random from the queue and
// never trained on, so what the detector does on them estimates what it does on the queue's
// trajectories without bias (docs/method.md, "Audit labels").
struct Estimate
{
    double value = std::nan("");
    double low = std::nan(""), high = std::nan(""); // 95 % interval
    int n = 0;                                       // trajectories (or trials) behind it
    bool defined() const { return std::isfinite(value); }
};

// Fewer audit trajectories than this give a value but no interval: a bootstrap of two or three
// trajectories has almost no distinct resamples and its interval would claim a precision the
// labels do not have.
inline constexpr int kMinimumAuditTrajectories = 5;
// ... and at least this many with a failing step and this many without: one failure cannot show
// how much failures differ from each other.
inline constexpr int kMinimumAuditPerClass = 2;

// Timestamp AUROC over every timestep of the audit trajectories (scores against per-step labels,
// 1 = failing), with a 95 % percentile interval from a bootstrap over trajectories (timesteps of
// one trajectory are not independent, so whole trajectories are resampled; stratified: those
// with a failing step and those without within their own group; 2,000 resamples, seeded; the
// expanded percentile interval, whose tails widen for few trajectories). NaN
// without both classes; no interval below kMinimumAuditTrajectories or kMinimumAuditPerClass.
Estimate auditTimestampAuroc(const std::vector<Eigen::VectorXf> &scores, const std::vector<Eigen::VectorXf> &labels,
                             unsigned seed = 0, int resamples = 2000);

// The Wilson score interval (95 %) of successes / trials; NaN value with no trials.
Estimate wilsonInterval(int successes, int trials);

// The band's alarms on the audit trajectories: precision = failed among the alarmed ones,
// recall = alarmed among the failed ones, each with its Wilson interval.
struct AlarmQuality
{
    Estimate precision, recall;
};
AlarmQuality auditAlarmQuality(const std::vector<bool> &alarmed, const std::vector<bool> &failed);

} // namespace failurespot
