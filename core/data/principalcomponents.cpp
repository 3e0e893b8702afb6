#include "principalcomponents.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace failurespot {

namespace {

// Extra directions iterated beside the k wanted: the k-th converges at the rate of the
// eigenvalue ratio lambda_(k + extra + 1) / lambda_k, so a few more make it fast.
constexpr Eigen::Index kExtraDirections = 10;
constexpr int kMinIterations = 3;
constexpr int kMaxIterations = 300;
// Ritz values converge quadratically in the subspace angle: 1e-12 on the values leaves the
// components accurate to about 1e-6, far below what a colour or a line on screen shows.
constexpr double kTolerance = 1e-12;
// Below this share of the total variance a direction is rounding noise, not a component.
constexpr double kNullVariance = 1e-9;
constexpr unsigned kSeed = 20240607;

Eigen::MatrixXd orthonormalColumns(const Eigen::MatrixXd &m)
{
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
    return qr.householderQ() * Eigen::MatrixXd::Identity(m.rows(), m.cols());
}

} // namespace

double PrincipalComponents::explained(int j) const
{
    if (j < 0 || j >= count() || totalVariance <= 0.0)
        return 0.0;
    return double(variance[j]) / totalVariance;
}

double PrincipalComponents::explainedByFirst(int k) const
{
    double sum = 0.0;
    for (int j = 0; j < std::min(k, count()); ++j)
        sum += explained(j);
    return sum;
}

PrincipalComponents fitPrincipalComponents(Eigen::Ref<const RowMatrixXf> rows, int count)
{
    PrincipalComponents pc;
    const Eigen::Index n = rows.rows(), d = rows.cols();
    pc.sampleCount = int(n);
    const Eigen::RowVectorXd mean = n > 0 ? Eigen::RowVectorXd(rows.cast<double>().colwise().mean()) : Eigen::RowVectorXd::Zero(d);
    pc.mean = mean.transpose().cast<float>();
    pc.components.resize(0, d);
    if (n < 2 || d == 0 || count <= 0)
        return pc;
    // Double precision for the products: a float sum over thousands of rows loses the small
    // components' digits.
    const Eigen::MatrixXd x = rows.cast<double>().rowwise() - mean; // n x F, centred
    pc.totalVariance = x.squaredNorm() / double(n - 1);
    if (!(pc.totalVariance > 0.0))
        return pc;
    const Eigen::Index k = std::min<Eigen::Index>({Eigen::Index(count), n - 1, d});
    const Eigen::Index block = std::min<Eigen::Index>({k + kExtraDirections, n, d});

    // Subspace iteration on the covariance X^T X / (n - 1) without forming it (F x F).
    std::mt19937 generator(kSeed);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd basis(d, block);
    for (Eigen::Index i = 0; i < basis.size(); ++i)
        basis.data()[i] = normal(generator);
    basis = orthonormalColumns(basis);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz;
    Eigen::VectorXd previous = Eigen::VectorXd::Constant(k, -1.0);
    for (int iteration = 0;; ++iteration) {
        const Eigen::MatrixXd scores = x * basis; // n x block
        ritz.compute(scores.transpose() * scores / double(n - 1)); // eigenvalues ascending
        const Eigen::VectorXd top = ritz.eigenvalues().reverse().head(k);
        const bool converged = iteration >= kMinIterations && (top - previous).cwiseAbs().maxCoeff() <= kTolerance * top(0);
        if (converged || iteration == kMaxIterations)
            break;
        previous = top;
        basis = orthonormalColumns(x.transpose() * scores);
    }

    const Eigen::MatrixXd vectors = basis * ritz.eigenvectors(); // F x block, ascending order
    Eigen::Index kept = 0;
    while (kept < k && ritz.eigenvalues()(block - 1 - kept) > kNullVariance * pc.totalVariance)
        ++kept;
    pc.components.resize(kept, d);
    pc.variance.resize(kept);
    for (Eigen::Index j = 0; j < kept; ++j) {
        Eigen::VectorXd v = vectors.col(block - 1 - j).normalized();
        Eigen::Index largest = 0;
        v.cwiseAbs().maxCoeff(&largest);
        if (v(largest) < 0.0)
            v = -v;
        pc.components.row(j) = v.transpose().cast<float>();
        pc.variance(j) = float(ritz.eigenvalues()(block - 1 - j));
    }
    return pc;
}

RowMatrixXf projectOntoComponents(const PrincipalComponents &pc, Eigen::Ref<const RowMatrixXf> rows)
{
    if (rows.cols() != pc.dimension())
        throw std::invalid_argument("projectOntoComponents: rows have " + std::to_string(rows.cols()) + " features, the components "
                                    + std::to_string(pc.dimension()));
    const RowMatrixXf centred = rows.rowwise() - pc.mean.transpose();
    return centred * pc.components.transpose();
}

RowMatrixXf standardizedScores(const PrincipalComponents &pc, Eigen::Ref<const RowMatrixXf> rows)
{
    RowMatrixXf scores = projectOntoComponents(pc, rows);
    for (int j = 0; j < pc.count(); ++j) {
        const float sd = std::sqrt(pc.variance(j));
        scores.col(j) = sd > 0.0f ? Eigen::VectorXf(scores.col(j) / sd) : Eigen::VectorXf::Zero(scores.rows());
    }
    return scores;
}

} // namespace failurespot
