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

int taskSlot(int taskId)
{
    return ((taskId % 64) + 64) % 64;
}

} // namespace

QString featureModelName(FeatureModel model)
{
    return model == FeatureModel::V1 ? QStringLiteral("v1") : QStringLiteral("v2");
}

std::optional<FeatureModel> featureModelByName(const QString &name)
{
    if (name == QLatin1String("v1"))
        return FeatureModel::V1;
    if (name == QLatin1String("v2"))
        return FeatureModel::V2;
    return std::nullopt;
}

FeatureMap::FeatureMap(int featureDim, FeatureModel model)
    : m_model(model)
{
    // Weights are drawn for the widest supported output and cut, so feature k means the same
    // thing whatever --feature-dim is. V2 has its own seed so V1's weights never change.
    constexpr int kMaxFeatures = 4096;
    const bool v1 = model == FeatureModel::V1;
    std::mt19937_64 rng(v1 ? 0x46535f4645415453ull : 0x46535f4645415432ull); // "FS_FEATS", "FS_FEAT2"
    const int latent = v1 ? kLatentDim : kLatentDimV2, hidden = v1 ? kHiddenDim : kHiddenDimV2;
    m_w1 = gaussian(rng, hidden, latent, 1.6f / std::sqrt(float(latent)));
    m_b1 = gaussian(rng, hidden, 1, 0.2f);
    m_tasks = gaussian(rng, kTaskEmbeddingDim, 64, 1.0f);
    const Eigen::MatrixXf w2 = gaussian(rng, kMaxFeatures, hidden, 1.5f / std::sqrt(float(hidden)));
    const Eigen::MatrixXf b2 = gaussian(rng, kMaxFeatures, 1, 0.1f);
    const int f = std::clamp(featureDim, 1, kMaxFeatures);
    m_w2 = w2.topRows(f);
    m_b2 = b2.topRows(f).col(0);
    if (!v1) {
        m_unlucky = gaussian(rng, kSceneDim, 64, 1.0f);
        m_unlucky.colwise().normalize();
    }
}

Eigen::VectorXf FeatureMap::apply(const Eigen::VectorXf &latent) const
{
    const Eigen::VectorXf hidden = (m_w1 * latent + m_b1).array().tanh();
    return (m_w2 * hidden + m_b2).array().tanh();
}

Eigen::VectorXf FeatureMap::taskEmbedding(int taskId) const
{
    return m_tasks.col(taskSlot(taskId));
}

Eigen::VectorXf FeatureMap::unluckyDirection(int taskId) const
{
    if (m_unlucky.size() == 0)
        return Eigen::VectorXf::Zero(kSceneDim);
    return m_unlucky.col(taskSlot(taskId));
}

} // namespace failurespot
