#include "embeddingclusters.h"

#include <algorithm>
#include <limits>
#include <random>

namespace failurespot {

std::vector<int> clusterEmbeddings(const std::vector<Eigen::VectorXf> &embeddings, int k, unsigned seed)
{
    const int n = int(embeddings.size());
    std::vector<int> assignment(size_t(n), 0);
    if (n == 0)
        return assignment;
    const Eigen::Index dim = embeddings.front().size();
    Eigen::MatrixXf x(n, std::max<Eigen::Index>(dim, 1));
    x.setZero();
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXf &e = embeddings[size_t(i)];
        if (e.size() != dim || dim == 0)
            continue;
        const float norm = e.norm();
        if (norm > 0)
            x.row(i) = e.transpose() / norm;
    }
    k = std::clamp(k, 1, n);
    // k-means++ seeding: each next centre drawn with probability proportional to the squared
    // distance to the nearest centre so far (uniform draws from raw mt19937 output, portable).
    std::mt19937 rng(seed * 2654435761u + 97u);
    auto uniform = [&] { return double(rng()) / (double(std::mt19937::max()) + 1.0); };
    Eigen::MatrixXf centres(k, x.cols());
    centres.row(0) = x.row(int(uniform() * n) % n);
    Eigen::VectorXd nearest = ((x.rowwise() - centres.row(0)).rowwise().squaredNorm()).cast<double>();
    for (int c = 1; c < k; ++c) {
        const double total = nearest.sum();
        int pick = 0;
        if (total > 0) {
            double target = uniform() * total;
            for (pick = 0; pick < n - 1; ++pick) {
                target -= nearest[pick];
                if (target < 0)
                    break;
            }
        }
        centres.row(c) = x.row(pick);
        nearest = nearest.cwiseMin(((x.rowwise() - centres.row(c)).rowwise().squaredNorm()).cast<double>());
    }
    for (int iteration = 0; iteration < 50; ++iteration) {
        bool changed = iteration == 0;
        for (int i = 0; i < n; ++i) {
            Eigen::Index best = 0;
            (centres.rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&best);
            if (assignment[size_t(i)] != int(best)) {
                assignment[size_t(i)] = int(best);
                changed = true;
            }
        }
        if (!changed)
            break;
        Eigen::MatrixXf sum = Eigen::MatrixXf::Zero(k, x.cols());
        std::vector<int> count(size_t(k), 0);
        for (int i = 0; i < n; ++i) {
            sum.row(assignment[size_t(i)]) += x.row(i);
            ++count[size_t(assignment[size_t(i)])];
        }
        for (int c = 0; c < k; ++c)
            if (count[size_t(c)] > 0) // an emptied cluster keeps its old centre
                centres.row(c) = sum.row(c) / float(count[size_t(c)]);
    }
    return assignment;
}

} // namespace failurespot
