#pragma once

#include "network.h"

namespace failurespot {

// p_t = sigmoid(w^T relu(... relu(h_t W_1 + b_1) ...) + b), one timestep at a time.
class MlpNetwork : public Network
{
public:
    explicit MlpNetwork(const DetectorConfig &config);

    void initialise(std::mt19937 &rng) override;
    Eigen::VectorXf forward(const Batch &batch, bool training, std::mt19937 *rng) override;
    void backward(const Eigen::Ref<const Eigen::VectorXf> &dLogits, Eigen::VectorXf &gradient) override;

private:
    struct Layer
    {
        Eigen::Index weight = 0; // offset of the (in x out) column-major weight matrix
        Eigen::Index bias = 0;
        int in = 0, out = 0;
    };
    using MatMap = Eigen::Map<Eigen::MatrixXf>;
    using ConstMatMap = Eigen::Map<const Eigen::MatrixXf>;
    MatMap weight(Eigen::VectorXf &v, const Layer &l) const { return MatMap(v.data() + l.weight, l.in, l.out); }
    ConstMatMap weight(const Eigen::VectorXf &v, const Layer &l) const { return ConstMatMap(v.data() + l.weight, l.in, l.out); }

    std::vector<Layer> m_layers; // hidden layers, then the output layer (out = 1)
    const RowMatrixXf *m_input = nullptr;
    std::vector<RowMatrixXf> m_activations; // after ReLU (and dropout) of each hidden layer
    std::vector<RowMatrixXf> m_masks;       // dropout scale per unit (empty when off)
};

} // namespace failurespot
