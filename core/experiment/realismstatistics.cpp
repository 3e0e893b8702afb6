#include "realismstatistics.h"
#include "data/notanumber.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace failurespot {

namespace {


// Rows are converted to double a block at a time, so the peak extra memory stays a few MB
// whatever the file's size.
constexpr Eigen::Index kBlockRows = 2048;

Eigen::RowVectorXd columnMean(const Eigen::Ref<const RowMatrixXf> &rows)
{
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(rows.cols());
    for (Eigen::Index r = 0; r < rows.rows(); r += kBlockRows) {
        const Eigen::Index n = std::min(kBlockRows, rows.rows() - r);
        sum += rows.middleRows(r, n).cast<double>().colwise().sum();
    }
    return rows.rows() > 0 ? Eigen::RowVectorXd(sum / double(rows.rows())) : sum;
}

} // namespace

double taskVarianceShare(const StackedFeatures &features, const std::vector<int> &taskOfTrajectory)
{
    const RowMatrixXf &x = features.rows;
    const Eigen::RowVectorXd mean = columnMean(x);
    // Two passes (means first, then centred squares) rather than sum x^2 - n mean^2, which
    // cancels catastrophically on features with a large offset.
    std::map<int, std::pair<Eigen::RowVectorXd, long long>> byTask; // task -> (sum of centred rows, rows)
    double total = 0.0;
    for (size_t k = 0; k + 1 < features.offsets.size(); ++k) {
        const Eigen::MatrixXd centred = features.trajectory(int(k)).cast<double>().rowwise() - mean;
        total += centred.squaredNorm();
        const auto it = byTask.try_emplace(taskOfTrajectory[k], Eigen::RowVectorXd::Zero(x.cols()), 0).first;
        it->second.first += centred.colwise().sum();
        it->second.second += centred.rows();
    }
    if (!(total > 0.0))
        return kNaN;
    // The task means are taken about the pooled mean already: n_k ||mean_k - mean||^2 = ||sum_k||^2 / n_k.
    double between = 0.0;
    for (const auto &[task, s] : byTask)
        if (s.second > 0)
            between += s.first.squaredNorm() / double(s.second);
    return between / total;
}

int effectiveDimension(const Eigen::Ref<const RowMatrixXf> &rows, double target)
{
    const Eigen::Index n = rows.rows(), f = rows.cols();
    if (n < 2 || f == 0)
        return 0;
    const Eigen::RowVectorXd mean = columnMean(rows);
    // The covariance X^T X (F x F) and the Gram matrix X X^T (N x N) of the centred rows have
    // the same nonzero eigenvalues: decompose whichever is smaller. Only the lower triangle is
    // accumulated (rankUpdate), and only eigenvalues are computed (no eigenvectors), which
    // makes a 1024-wide covariance take about a second.
    Eigen::MatrixXd scatter;
    if (f <= n) {
        scatter = Eigen::MatrixXd::Zero(f, f);
        for (Eigen::Index r = 0; r < n; r += kBlockRows) {
            const Eigen::Index m = std::min(kBlockRows, n - r);
            const Eigen::MatrixXd block = rows.middleRows(r, m).cast<double>().rowwise() - mean;
            scatter.selfadjointView<Eigen::Lower>().rankUpdate(block.transpose());
        }
    } else {
        const Eigen::MatrixXd centred = rows.cast<double>().rowwise() - mean;
        scatter = Eigen::MatrixXd::Zero(n, n);
        scatter.selfadjointView<Eigen::Lower>().rankUpdate(centred);
    }
    return effectiveDimensionOfScatter(scatter, target);
}

int effectiveDimensionOfScatter(const Eigen::MatrixXd &scatter, double target)
{
    if (scatter.rows() == 0)
        return 0;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(scatter, Eigen::EigenvaluesOnly);
    const Eigen::VectorXd lambda = solver.eigenvalues().cwiseMax(0.0); // ascending; rounding can give -1e-13
    const double total = lambda.sum();
    if (!(total > 0.0))
        return 0;
    // A relative slack of 1e-9: when k components hold exactly the target (nine of ten equal
    // directions at 90 %) the answer is k, whichever way the eigenvalues happen to round.
    double cumulative = 0.0;
    for (Eigen::Index k = lambda.size() - 1; k >= 0; --k) {
        cumulative += lambda[k];
        if (cumulative >= target * total * (1.0 - 1e-9))
            return int(lambda.size() - k);
    }
    return int(lambda.size());
}

double lag1Autocorrelation(const Eigen::Ref<const RowMatrixXf> &trajectory)
{
    const Eigen::Index T = trajectory.rows();
    if (T < 3)
        return kNaN;
    const Eigen::MatrixXd x = trajectory.cast<double>();
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const double denominator = centred.squaredNorm();
    if (!(denominator > 0.0))
        return kNaN;
    const double numerator = centred.topRows(T - 1).cwiseProduct(centred.bottomRows(T - 1)).sum();
    return numerator / denominator;
}

TemporalSmoothness temporalSmoothness(const StackedFeatures &features)
{
    std::vector<double> r;
    for (size_t k = 0; k + 1 < features.offsets.size(); ++k) {
        const double value = lag1Autocorrelation(features.trajectory(int(k)));
        if (!std::isnan(value))
            r.push_back(value);
    }
    TemporalSmoothness s;
    s.trajectories = int(r.size());
    s.median = medianOf(std::move(r));
    return s;
}

double medianOf(std::vector<double> values)
{
    if (values.empty())
        return kNaN;
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + long(mid), values.end());
    double median = values[mid];
    if (values.size() % 2 == 0) // the mean of the two middle values, as numpy's median
        median = 0.5 * (median + *std::max_element(values.begin(), values.begin() + long(mid)));
    return median;
}

} // namespace failurespot
