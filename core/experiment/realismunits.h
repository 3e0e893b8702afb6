#pragma once

#include "experiment/realismdetection.h"

#include <Eigen/Core>

#include <vector>

namespace failurespot {

// Statistics 2, 3, 4 and 6 of one bootstrap resample (NaN where undefined).
struct RealismResample
{
    double taskShare, effectiveDimension, smoothness, stacAuroc, meanRatio;
};

// Per-unit scatter matrices (units x F^2 doubles) are kept up to this size (256 MB); past it,
// units are pooled into groups (realismunits.cpp).
inline constexpr long long kMaxScatterDoubles = 1LL << 25;

// The parts of statistics 2, 3, 4 and 6 of one file that each bootstrap unit contributes, from
// which the statistics of any resample of units follow without reading the rows again
// (docs/method.md, "Realism statistics", intervals). A unit is a task; in a one-task file a
// trajectory. When units x F^2 would pass maxScatterDoubles, the units are first pooled into
// floor(maxScatterDoubles / F^2) (at least 2) groups of about equal size, in a seeded random
// order, and the groups are the units.
class RealismUnits
{
public:
    RealismUnits(const DatasetArrays &data, unsigned seed = 0, long long maxScatterDoubles = kMaxScatterDoubles);

    int count() const { return int(m_units.size()); }
    bool byTask() const { return m_byTask; }
    bool grouped() const { return m_grouped; }

    // The statistics of the resample that takes unit u weights[u] times (count() weights).
    // Every weight 1 gives the file's own statistics (up to rounding: tested).
    RealismResample statistics(const std::vector<int> &weights) const;

private:
    // The rows of one task inside a unit: their count, sum (centred by the file's mean, so
    // sums of large offsets do not cancel) and sum of squares about their own mean.
    struct TaskPart
    {
        int task;
        double rows;
        Eigen::RowVectorXd sum;
        double withinSquares;
    };
    struct Unit
    {
        std::vector<int> trajectories;
        std::vector<TaskPart> parts;
        double rows = 0.0;
        Eigen::RowVectorXd sum;  // centred by the file's mean
        Eigen::MatrixXd scatter; // about the unit's own mean; lower triangle
    };

    double taskShare(const std::vector<int> &weights) const;
    double effectiveDimension(const std::vector<int> &weights) const;

    std::vector<Unit> m_units;
    std::vector<double> m_lag1; // per trajectory, NaN where undefined
    std::vector<TrajectoryActionSide> m_action; // empty when statistic 6 does not apply
    bool m_byTask = true, m_grouped = false;
};

} // namespace failurespot
