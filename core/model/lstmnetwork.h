#pragma once

#include "network.h"

namespace failurespot {

// A causal one-layer LSTM over each trajectory segment, then Linear and sigmoid per step:
//   [i f g o] = h_t Wx + h_{t-1} Wh + b,  c_t = f c_{t-1} + i g,  y_t = o tanh(c_t),
//   logit_t = y_t . w + b_out   (i, f, o sigmoid; g tanh; state starts at zero).
// The input projection of every row is one large product; only the recurrence walks time.
class LstmNetwork : public Network
{
public:
    explicit LstmNetwork(const DetectorConfig &config);

    void initialise(std::mt19937 &rng) override;
    Eigen::VectorXf forward(const Batch &batch, bool training, std::mt19937 *rng) override;
    void backward(const Eigen::Ref<const Eigen::VectorXf> &dLogits, Eigen::VectorXf &gradient) override;

    // One step of the recurrence for the online monitor: updates (hidden, cell) in place and
    // returns the logit. `gates` is scratch of size 4H.
    float step(const Eigen::Ref<const Eigen::RowVectorXf> &input, Eigen::RowVectorXf &hidden,
               Eigen::RowVectorXf &cell, Eigen::RowVectorXf &gates) const;

private:
    using ConstMatMap = Eigen::Map<const Eigen::MatrixXf>;
    using MatMap = Eigen::Map<Eigen::MatrixXf>;
    ConstMatMap wx() const { return ConstMatMap(m_parameters.data(), m_config.inputDim, 4 * m_hidden); }
    ConstMatMap wh() const { return ConstMatMap(m_parameters.data() + m_whOffset, m_hidden, 4 * m_hidden); }
    auto bias() const { return m_parameters.segment(m_biasOffset, 4 * m_hidden); }
    auto outWeight() const { return m_parameters.segment(m_outOffset, m_hidden); }
    float outBias() const { return m_parameters[m_outOffset + m_hidden]; }

    int m_hidden = 0;
    Eigen::Index m_whOffset = 0, m_biasOffset = 0, m_outOffset = 0;

    // Forward caches, one row per batch row.
    const Batch *m_batch = nullptr;
    RowMatrixXf m_gates;  // activated [i f g o]
    RowMatrixXf m_cells;  // c_t
    RowMatrixXf m_hiddens; // y_t
    std::vector<int> m_order; // segments by decreasing length, so active ones form a prefix
};

} // namespace failurespot
