#include "featuremap.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace failurespot {

namespace {

Eigen::MatrixXf gaussian(std::mt19937_64 &rng, int rows, int cols, float scale)
{
    std::normal_distribution<float> normal(0.0f, scale);
    Eigen::MatrixXf m(rows, cols);
    for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r)
            m(r, c) = normal(rng);
    return m;
}

} // namespace

FeatureMap::FeatureMap(int featureDim)
{
    // Weights are drawn for the widest supported output and cut, so feature k means the same
    // thing whatever --feature-dim is.
    constexpr int kMaxFeatures = 4096;
    std::mt19937_64 rng(0x46535f4645415453ull); // "FS_FEATS", independent of any rollout seed
    m_w1 = gaussian(rng, kHiddenDim, kLatentDim, 1.6f / std::sqrt(float(kLatentDim)));
    m_b1 = gaussian(rng, kHiddenDim, 1, 0.2f);
    m_tasks = gaussian(rng, kTaskEmbeddingDim, 64, 1.0f);
    const Eigen::MatrixXf w2 = gaussian(rng, kMaxFeatures, kHiddenDim, 1.5f / std::sqrt(float(kHiddenDim)));
    const Eigen::MatrixXf b2 = gaussian(rng, kMaxFeatures, 1, 0.1f);
    const int f = std::clamp(featureDim, 1, kMaxFeatures);
    m_w2 = w2.topRows(f);
    m_b2 = b2.topRows(f).col(0);
}

Eigen::VectorXf FeatureMap::apply(const Eigen::VectorXf &latent) const
{
    const Eigen::VectorXf hidden = (m_w1 * latent + m_b1).array().tanh();
    return (m_w2 * hidden + m_b2).array().tanh();
}

Eigen::VectorXf FeatureMap::taskEmbedding(int taskId) const
{
    return m_tasks.col(((taskId % 64) + 64) % 64);
}

} // namespace failurespot
