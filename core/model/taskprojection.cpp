#include "taskprojection.h"

#include "tasknormalizer.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <QString>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace failurespot {

Eigen::MatrixXd ridgeWeights(const Eigen::MatrixXd &x, const Eigen::MatrixXd &y, double ridge)
{
    // W = (X^T X + lambda I)^-1 X^T Y = X^T (X X^T + lambda I)^-1 Y: the smaller system of the two
    // (1,500 early-window rows of 1,024 hidden features, or 9,000 rows of 11 statistics). Either
    // way W's columns lie in X's row space, orthogonal to the directions already removed.
    if (x.rows() <= x.cols()) {
        Eigen::MatrixXd gram = x * x.transpose();
        gram.diagonal().array() += ridge;
        return x.transpose() * gram.ldlt().solve(y);
    }
    Eigen::MatrixXd gram = x.transpose() * x;
    gram.diagonal().array() += ridge;
    return gram.ldlt().solve(x.transpose() * y);
}

Eigen::MatrixXd taskPredictiveDirections(const Eigen::MatrixXd &standardisedRows, const std::vector<int> &rowTask,
                                         int maxDirections, int iterations)
{
    std::vector<int> tasks(rowTask);
    std::sort(tasks.begin(), tasks.end());
    tasks.erase(std::unique(tasks.begin(), tasks.end()), tasks.end());
    const Eigen::Index n = standardisedRows.rows(), f = standardisedRows.cols();
    Eigen::MatrixXd directions(f, 0);
    if (tasks.size() < 2 || n < 2 || maxDirections <= 0)
        return directions;
    // One-hot task targets, centred (the intercept is not a direction).
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(n, Eigen::Index(tasks.size()));
    for (Eigen::Index r = 0; r < n; ++r)
        y(r, std::lower_bound(tasks.begin(), tasks.end(), rowTask[size_t(r)]) - tasks.begin()) = 1.0;
    y.rowwise() -= y.colwise().mean();
    Eigen::MatrixXd x = standardisedRows;
    x.rowwise() -= x.colwise().mean();
    const double ridge = 0.1 * double(n);
    for (int it = 0; it < iterations && directions.cols() < maxDirections; ++it) {
        const Eigen::MatrixXd w = ridgeWeights(x, y, ridge);
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(w);
        const Eigen::Index rank = std::min<Eigen::Index>(qr.rank(), maxDirections - directions.cols());
        if (rank == 0)
            break;
        const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(f, rank);
        x -= (x * q) * q.transpose();
        directions.conservativeResize(f, directions.cols() + rank);
        directions.rightCols(rank) = q;
    }
    return directions;
}

TaskProjection::TaskProjection(Eigen::RowVectorXf mean, Eigen::RowVectorXf scale, Eigen::MatrixXf directions)
    : m_mean(std::move(mean))
    , m_scale(std::move(scale))
    , m_directions(std::move(directions))
{
    const Eigen::Index f = m_mean.size();
    if (f == 0 || !m_mean.allFinite())
        throw std::invalid_argument("'mean' is empty or holds a non-finite value");
    if (m_scale.size() != f)
        throw std::invalid_argument(QStringLiteral("'scale' has %1 values, expected %2").arg(m_scale.size()).arg(f).toStdString());
    for (Eigen::Index j = 0; j < f; ++j)
        if (!std::isfinite(m_scale[j]) || m_scale[j] <= 0.0f)
            throw std::invalid_argument(QStringLiteral("'scale'[%1] is not a positive number").arg(j).toStdString());
    if (m_directions.size() > 0 && (m_directions.rows() != f || m_directions.cols() > f))
        throw std::invalid_argument(QStringLiteral("'directions' is %1 x %2, expected %3 rows and at most %3 columns")
                                        .arg(m_directions.rows()).arg(m_directions.cols()).arg(f).toStdString());
    if (!m_directions.allFinite())
        throw std::invalid_argument("'directions' holds a non-finite value");
}

TaskProjection TaskProjection::fit(const RowMatrixXf &rows, const std::vector<int> &blockOffsets, const std::vector<int> &blockTask,
                                   const Options &options)
{
    if (blockOffsets.size() != blockTask.size() + 1 || blockOffsets.front() != 0 || blockOffsets.back() != rows.rows())
        throw std::invalid_argument("task projection: the blocks do not cover the rows");
    if (rows.rows() == 0 || rows.cols() == 0)
        throw std::invalid_argument("task projection: no rows to fit on");
    const int width = int(rows.cols());
    // The z-scoring statistics: one key, merged block by block (TaskNormalizer's Welford/Chan
    // merge), so they are those of all rows at once.
    TaskNormalizer::Options standardise;
    standardise.mode = TaskNormalization::Standardise;
    TaskNormalizer statistics(width, standardise);
    std::vector<int> rowTask;
    for (size_t b = 0; b < blockTask.size(); ++b) {
        const int n = blockOffsets[b + 1] - blockOffsets[b];
        statistics.observe(QString(), rows.middleRows(blockOffsets[b], n));
        rowTask.insert(rowTask.end(), size_t(n), blockTask[b]);
    }
    const TaskStatistics &s = statistics.pooled();
    const double dof = double(std::max<long long>(s.count - 1, 1));
    const Eigen::VectorXd variance = (s.m2 / dof).cwiseMax(standardise.varianceFloor);
    TaskProjection projection(s.mean.transpose().cast<float>(), variance.cwiseSqrt().cwiseInverse().transpose().cast<float>(),
                              Eigen::MatrixXf());
    RowMatrixXf standardisedRows = rows;
    projection.applyTo(standardisedRows);
    const Eigen::MatrixXd directions =
        taskPredictiveDirections(standardisedRows.cast<double>(), rowTask, options.directionLimit(width), options.iterations);
    if (directions.cols() > 0) {
        // An orthonormal basis of their span (rank-revealing, so dependent ones drop).
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(directions);
        const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(width, qr.rank());
        projection.m_directions = q.cast<float>();
    }
    return projection;
}

void TaskProjection::applyTo(Eigen::Ref<RowMatrixXf> rows) const
{
    if (rows.cols() != m_mean.size())
        throw std::invalid_argument(
            QStringLiteral("task projection: rows have %1 columns, expected %2").arg(rows.cols()).arg(m_mean.size()).toStdString());
    rows.rowwise() -= m_mean;
    rows.array().rowwise() *= m_scale.array();
    if (m_directions.size() > 0)
        rows -= (rows * m_directions) * m_directions.transpose();
}

} // namespace failurespot
