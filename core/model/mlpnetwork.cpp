#include "mlpnetwork.h"

#include <cmath>

namespace failurespot {

MlpNetwork::MlpNetwork(const DetectorConfig &config)
    : Network(config)
{
    Eigen::Index offset = 0;
    int in = config.inputDim;
    std::vector<int> widths = config.hiddenLayers;
    widths.push_back(1);
    for (int out : widths) {
        Layer l;
        l.in = in;
        l.out = out;
        l.weight = offset;
        offset += Eigen::Index(in) * out;
        l.bias = offset;
        offset += out;
        m_layers.push_back(l);
        in = out;
    }
    m_parameters = Eigen::VectorXf::Zero(offset);
}

void MlpNetwork::initialise(std::mt19937 &rng)
{
    for (const Layer &l : m_layers) {
        const float bound = 1.0f / std::sqrt(float(l.in));
        std::uniform_real_distribution<float> uniform(-bound, bound);
        for (Eigen::Index i = l.weight; i < l.bias + l.out; ++i)
            m_parameters[i] = uniform(rng);
    }
}

Eigen::VectorXf MlpNetwork::forward(const Batch &batch, bool training, std::mt19937 *rng)
{
    m_input = &batch.inputs;
    const size_t hidden = m_layers.size() - 1;
    m_activations.resize(hidden);
    m_masks.assign(hidden, RowMatrixXf());
    const bool dropout = training && m_config.dropout > 0.0f && rng;
    for (size_t k = 0; k < hidden; ++k) {
        const Layer &l = m_layers[k];
        const RowMatrixXf &in = k == 0 ? batch.inputs : m_activations[k - 1];
        RowMatrixXf &a = m_activations[k];
        a.noalias() = in * weight(m_parameters, l);
        a.rowwise() += m_parameters.segment(l.bias, l.out).transpose();
        a = a.cwiseMax(0.0f);
        if (dropout) {
            std::bernoulli_distribution keep(1.0 - m_config.dropout);
            const float scale = 1.0f / (1.0f - m_config.dropout);
            m_masks[k].resize(a.rows(), a.cols());
            for (Eigen::Index i = 0; i < a.size(); ++i)
                m_masks[k].data()[i] = keep(*rng) ? scale : 0.0f;
            a.array() *= m_masks[k].array();
        }
    }
    const Layer &o = m_layers.back();
    const RowMatrixXf &last = hidden ? m_activations.back() : batch.inputs;
    Eigen::VectorXf logits = last * weight(m_parameters, o).col(0);
    logits.array() += m_parameters[o.bias];
    return logits;
}

void MlpNetwork::backward(const Eigen::Ref<const Eigen::VectorXf> &dLogits, Eigen::VectorXf &gradient)
{
    gradient.setZero(m_parameters.size());
    const size_t hidden = m_layers.size() - 1;
    const Layer &o = m_layers.back();
    const RowMatrixXf &last = hidden ? m_activations.back() : *m_input;
    weight(gradient, o).col(0).noalias() = last.transpose() * dLogits;
    gradient[o.bias] = dLogits.sum();
    if (hidden == 0)
        return;
    RowMatrixXf delta = dLogits * weight(m_parameters, o).col(0).transpose(); // d loss / d a_last
    for (size_t k = hidden; k-- > 0;) {
        const Layer &l = m_layers[k];
        const RowMatrixXf &a = m_activations[k];
        // ReLU (and dropout) derivative: a > 0 exactly where the unit was active and kept.
        delta = (a.array() > 0.0f).select(delta.array(), 0.0f).matrix();
        if (m_masks[k].size() != 0)
            delta.array() *= m_masks[k].array();
        const RowMatrixXf &in = k == 0 ? *m_input : m_activations[k - 1];
        weight(gradient, l).noalias() = in.transpose() * delta;
        gradient.segment(l.bias, l.out) = delta.colwise().sum().transpose();
        if (k > 0) {
            RowMatrixXf next = delta * weight(m_parameters, l).transpose();
            delta.swap(next);
        }
    }
}

} // namespace failurespot
