#pragma once

#include <Eigen/Core>

namespace failurespot {

// The simulated VLA's hidden state: a fixed random two-layer network applied to a latent
// description of the situation. The weights come from a constant seed, never the rollout
// seed, so every file (and every policy) shares one feature space and a detector trained on
// one simulated file applies to another.
class FeatureMap
{
public:
    static constexpr int kLatentDim = 24;
    static constexpr int kHiddenDim = 64;
    static constexpr int kTaskEmbeddingDim = 8;

    explicit FeatureMap(int featureDim);

    int featureDim() const { return int(m_w2.rows()); }
    Eigen::VectorXf apply(const Eigen::VectorXf &latent) const;
    // A fixed embedding of the task's instruction (same for all policies and seeds).
    Eigen::VectorXf taskEmbedding(int taskId) const;

private:
    Eigen::MatrixXf m_w1;
    Eigen::VectorXf m_b1;
    Eigen::MatrixXf m_w2;
    Eigen::VectorXf m_b2;
    Eigen::MatrixXf m_tasks;  // kTaskEmbeddingDim x 64 task slots
};

} // namespace failurespot
