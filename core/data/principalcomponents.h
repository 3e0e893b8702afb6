#pragma once

#include "trajectory.h"

#include <Eigen/Core>

namespace failurespot {

// The leading principal components of a set of feature rows (rows are samples, columns are
// features), as the workbench's features view and any other summary of a representation use
// them: a fixed basis, so scores of different trajectories are comparable.
struct PrincipalComponents
{
    Eigen::VectorXf mean;        // F: the sample mean that projections subtract
    RowMatrixXf components;      // k x F: unit rows, by decreasing variance
    Eigen::VectorXf variance;    // k: sample variance along each component (n - 1 divisor)
    double totalVariance = 0.0;  // trace of the sample covariance: the denominator of "explained"
    int sampleCount = 0;         // n, the rows the fit saw

    int count() const { return int(components.rows()); }
    int dimension() const { return int(mean.size()); }
    // Share of the total variance along component j, in [0, 1], and along the first k together.
    double explained(int j) const;
    double explainedByFirst(int k) const;
};

// Fits the `count` leading components of `rows` (n x F). Fewer come back when the data has
// fewer directions of non-zero variance (rank, n - 1 or F), none for fewer than two rows.
// Each component's sign is fixed so that its largest-magnitude coordinate is positive: the same
// data always gives the same axes. Subspace iteration with a fixed seed: deterministic, and
// O(n F k) per iteration instead of the O(F^3) of a full eigendecomposition (a 1024-d
// covariance takes seconds, the top 8 components a few milliseconds).
PrincipalComponents fitPrincipalComponents(Eigen::Ref<const RowMatrixXf> rows, int count);

// Scores of `rows` (T x F) on the components: T x k, (x - mean) . component_j.
RowMatrixXf projectOntoComponents(const PrincipalComponents &pc, Eigen::Ref<const RowMatrixXf> rows);

// The same scores in units of each component's standard deviation over the fitted sample
// (a z-score: 0 at the mean, +-1 one standard deviation out); 0 for a component without variance.
RowMatrixXf standardizedScores(const PrincipalComponents &pc, Eigen::Ref<const RowMatrixXf> rows);

} // namespace failurespot
