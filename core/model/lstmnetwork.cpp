#include "lstmnetwork.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace failurespot {

namespace {

inline float sigmoid(float x)
{
    return 1.0f / (1.0f + std::exp(-x));
}

// Activates the pre-activations of one row in place: sigmoid for i, f, o and tanh for g.
inline void activate(float *g, int H)
{
    for (int k = 0; k < 2 * H; ++k)
        g[k] = sigmoid(g[k]);
    for (int k = 2 * H; k < 3 * H; ++k)
        g[k] = std::tanh(g[k]);
    for (int k = 3 * H; k < 4 * H; ++k)
        g[k] = sigmoid(g[k]);
}

} // namespace

LstmNetwork::LstmNetwork(const DetectorConfig &config)
    : Network(config)
    , m_hidden(config.lstmHidden)
{
    const Eigen::Index F = config.inputDim, H = m_hidden;
    m_whOffset = F * 4 * H;
    m_biasOffset = m_whOffset + H * 4 * H;
    m_outOffset = m_biasOffset + 4 * H;
    m_parameters = Eigen::VectorXf::Zero(m_outOffset + H + 1);
}

void LstmNetwork::initialise(std::mt19937 &rng)
{
    const float bound = 1.0f / std::sqrt(float(m_hidden));
    std::uniform_real_distribution<float> uniform(-bound, bound);
    for (Eigen::Index i = 0; i < m_parameters.size(); ++i)
        m_parameters[i] = uniform(rng);
}

Eigen::VectorXf LstmNetwork::forward(const Batch &batch, bool, std::mt19937 *)
{
    m_batch = &batch;
    const int H = m_hidden;
    const Eigen::Index n = batch.inputs.rows();
    m_gates.noalias() = batch.inputs * wx();
    m_gates.rowwise() += bias().transpose();
    m_cells.resize(n, H);
    m_hiddens.resize(n, H);

    const int segments = int(batch.offsets.size()) - 1;
    m_order.resize(size_t(segments));
    std::iota(m_order.begin(), m_order.end(), 0);
    auto length = [&](int j) { return batch.offsets[size_t(j) + 1] - batch.offsets[size_t(j)]; };
    std::stable_sort(m_order.begin(), m_order.end(), [&](int a, int b) { return length(a) > length(b); });
    const int longest = segments ? length(m_order.front()) : 0;

    RowMatrixXf previous(segments, H), recurrent;
    for (int t = 0; t < longest; ++t) {
        int active = 0;
        while (active < segments && length(m_order[size_t(active)]) > t)
            ++active;
        if (t > 0) {
            for (int a = 0; a < active; ++a)
                previous.row(a) = m_hiddens.row(batch.offsets[size_t(m_order[size_t(a)])] + t - 1);
            recurrent.noalias() = previous.topRows(active) * wh();
        }
        for (int a = 0; a < active; ++a) {
            const int row = batch.offsets[size_t(m_order[size_t(a)])] + t;
            float *g = m_gates.row(row).data();
            if (t > 0)
                m_gates.row(row) += recurrent.row(a);
            activate(g, H);
            for (int k = 0; k < H; ++k) {
                const float cPrev = t > 0 ? m_cells(row - 1, k) : 0.0f;
                const float c = g[H + k] * cPrev + g[k] * g[2 * H + k];
                m_cells(row, k) = c;
                m_hiddens(row, k) = g[3 * H + k] * std::tanh(c);
            }
        }
    }
    Eigen::VectorXf logits = m_hiddens * outWeight();
    logits.array() += outBias();
    return logits;
}

void LstmNetwork::backward(const Eigen::Ref<const Eigen::VectorXf> &dLogits, Eigen::VectorXf &gradient)
{
    const Batch &batch = *m_batch;
    const int H = m_hidden;
    const Eigen::Index n = batch.inputs.rows();
    gradient.setZero(m_parameters.size());
    gradient.segment(m_outOffset, H).noalias() = m_hiddens.transpose() * dLogits;
    gradient[m_outOffset + H] = dLogits.sum();

    RowMatrixXf dY = dLogits * outWeight().transpose(); // d loss / d y_t from the output layer
    RowMatrixXf dGates(n, 4 * H);
    MatMap dWh(gradient.data() + m_whOffset, H, 4 * H);

    const int segments = int(batch.offsets.size()) - 1;
    auto length = [&](int j) { return batch.offsets[size_t(j) + 1] - batch.offsets[size_t(j)]; };
    const int longest = segments ? length(m_order.front()) : 0;
    RowMatrixXf dHidden = RowMatrixXf::Zero(segments, H); // from step t+1 through Wh
    RowMatrixXf dCell = RowMatrixXf::Zero(segments, H);
    RowMatrixXf previous(segments, H), block(segments, 4 * H);
    for (int t = longest - 1; t >= 0; --t) {
        int active = 0;
        while (active < segments && length(m_order[size_t(active)]) > t)
            ++active;
        for (int a = 0; a < active; ++a) {
            const int row = batch.offsets[size_t(m_order[size_t(a)])] + t;
            const float *g = m_gates.row(row).data();
            float *d = dGates.row(row).data();
            for (int k = 0; k < H; ++k) {
                const float i = g[k], f = g[H + k], gg = g[2 * H + k], o = g[3 * H + k];
                const float c = m_cells(row, k), tc = std::tanh(c);
                const float dy = dY(row, k) + dHidden(a, k);
                const float dc = dCell(a, k) + dy * o * (1.0f - tc * tc);
                const float cPrev = t > 0 ? m_cells(row - 1, k) : 0.0f;
                d[k] = dc * gg * i * (1.0f - i);
                d[H + k] = dc * cPrev * f * (1.0f - f);
                d[2 * H + k] = dc * i * (1.0f - gg * gg);
                d[3 * H + k] = dy * tc * o * (1.0f - o);
                dCell(a, k) = dc * f;
            }
            block.row(a) = dGates.row(row);
            if (t > 0)
                previous.row(a) = m_hiddens.row(row - 1);
        }
        if (t > 0) {
            dWh.noalias() += previous.topRows(active).transpose() * block.topRows(active);
            dHidden.topRows(active).noalias() = block.topRows(active) * wh().transpose();
        }
    }
    MatMap(gradient.data(), m_config.inputDim, 4 * H).noalias() = batch.inputs.transpose() * dGates;
    gradient.segment(m_biasOffset, 4 * H) = dGates.colwise().sum().transpose();
}

float LstmNetwork::step(const Eigen::Ref<const Eigen::RowVectorXf> &input, Eigen::RowVectorXf &hidden,
                        Eigen::RowVectorXf &cell, Eigen::RowVectorXf &gates) const
{
    const int H = m_hidden;
    // Same order of additions as forward(): (x Wx + b) + h Wh.
    gates.noalias() = input * wx();
    gates += bias().transpose();
    gates.noalias() += hidden * wh();
    activate(gates.data(), H);
    for (int k = 0; k < H; ++k) {
        cell[k] = gates[H + k] * cell[k] + gates[k] * gates[2 * H + k];
        hidden[k] = gates[3 * H + k] * std::tanh(cell[k]);
    }
    return hidden.dot(outWeight().transpose()) + outBias();
}

} // namespace failurespot
