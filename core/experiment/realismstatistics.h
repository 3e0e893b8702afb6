#pragma once

#include "model/trainingdata.h"

#include <vector>

namespace failurespot {

// The realism report's statistics of the features alone (docs/method.md, "Realism statistics").
// Rows are timestamps of every trajectory, stacked; raw features (no z-scoring), centred by the
// pooled mean. Sums run in double: the data are float, but sums over 10^5 rows are not.

// Statistic 2, the share of feature variance explained by task identity:
//   sum_f sum_k n_k (mean_k,f - mean_f)^2 / sum_f sum_rows (x_f - mean_f)^2
// with every row assigned its trajectory's task (taskOfTrajectory, in stacking order).
// NaN when the features do not vary at all.
double taskVarianceShare(const StackedFeatures &features, const std::vector<int> &taskOfTrajectory);

// Statistic 3: the smallest number of principal components of the centred rows whose
// eigenvalues sum to at least `target` of the total variance (0 when nothing varies).
int effectiveDimension(const Eigen::Ref<const RowMatrixXf> &rows, double target = 0.9);

// The same count from a scatter matrix of centred rows (symmetric; only its lower triangle is
// read), so the bootstrap (realismunits.h) can count on scatters it sums from parts.
int effectiveDimensionOfScatter(const Eigen::MatrixXd &scatter, double target = 0.9);

// Lag-1 autocorrelation of one trajectory (T x F), pooled over features, each feature centred
// by the trajectory's own mean:
//   r = sum_f sum_t (x_t,f - m_f)(x_t+1,f - m_f) / sum_f sum_t (x_t,f - m_f)^2
// NaN when T < 3 or the trajectory is constant.
double lag1Autocorrelation(const Eigen::Ref<const RowMatrixXf> &trajectory);

struct TemporalSmoothness
{
    double median = 0.0;  // NaN when no trajectory counts
    int trajectories = 0; // those with T >= 3 that vary
};

// Statistic 4: the median of lag1Autocorrelation over the trajectories where it is defined.
TemporalSmoothness temporalSmoothness(const StackedFeatures &features);

// numpy's median (the mean of the two middle values for an even count); NaN when empty.
double medianOf(std::vector<double> values);

} // namespace failurespot
