#pragma once

#include <Eigen/Core>

#include <QString>

#include <optional>

namespace failurespot {

// Which representation model makes the simulated hidden states. V1 is the original hand-made
// latent (the failure shows only after t_dev); V2 is calibrated against real pi0.5 hidden
// states and pi0 action statistics (docs/simulator.md, "The calibrated feature model").
enum class FeatureModel { V1, V2 };

QString featureModelName(FeatureModel model);
std::optional<FeatureModel> featureModelByName(const QString &name);

// The simulated VLA's hidden state: a fixed random two-layer network applied to a latent
// description of the situation. The weights come from a constant seed, never the rollout
// seed, so every file (and every policy) shares one feature space and a detector trained on
// one simulated file applies to another.
class FeatureMap
{
public:
    static constexpr int kLatentDim = 24;      // V1
    static constexpr int kHiddenDim = 64;      // V1
    static constexpr int kLatentDimV2 = 48;
    static constexpr int kHiddenDimV2 = 128;
    static constexpr int kTaskEmbeddingDim = 8;
    static constexpr int kSceneDim = 12;       // V2: the rollout's initial scene

    explicit FeatureMap(int featureDim, FeatureModel model = FeatureModel::V1);

    FeatureModel model() const { return m_model; }
    int featureDim() const { return int(m_w2.rows()); }
    int latentDim() const { return int(m_w1.cols()); }
    Eigen::VectorXf apply(const Eigen::VectorXf &latent) const;
    // A fixed embedding of the task's instruction (same for all policies and seeds).
    Eigen::VectorXf taskEmbedding(int taskId) const;
    // V2: the task's direction in scene space along which starts are unlucky (unit length).
    Eigen::VectorXf unluckyDirection(int taskId) const;

private:
    FeatureModel m_model;
    Eigen::MatrixXf m_w1;
    Eigen::VectorXf m_b1;
    Eigen::MatrixXf m_w2;
    Eigen::VectorXf m_b2;
    Eigen::MatrixXf m_tasks;  // kTaskEmbeddingDim x 64 task slots
    Eigen::MatrixXf m_unlucky; // kSceneDim x 64 task slots (V2)
};

} // namespace failurespot
