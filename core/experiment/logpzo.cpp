#include "logpzo.h"
#include "model/adamoptimizer.h"

#include "model/trainer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace failurespot {

namespace {

using MatMap = Eigen::Map<Eigen::MatrixXf>;
using ConstMatMap = Eigen::Map<const Eigen::MatrixXf>;

constexpr float kPi = 3.14159265358979f;


RowMatrixXf silu(const RowMatrixXf &z)
{
    return (z.array() / (1.0f + (-z.array()).exp())).matrix();
}

} // namespace

LogpZoNetwork::LogpZoNetwork(int features, int hidden)
    : m_features(features)
    , m_hidden(hidden)
{
    const Eigen::Index in = features + 2 * kFrequencies;
    Eigen::Index offset = 0;
    auto take = [&offset](Eigen::Index size) {
        const Eigen::Index at = offset;
        offset += size;
        return at;
    };
    m_w1 = take(in * hidden);
    m_b1 = take(hidden);
    m_w2 = take(Eigen::Index(hidden) * hidden);
    m_b2 = take(hidden);
    m_w3 = take(Eigen::Index(hidden) * features);
    m_b3 = take(features);
    m_parameters = Eigen::VectorXf::Zero(offset);
}

void LogpZoNetwork::initialise(std::mt19937 &rng)
{
    const Eigen::Index in = m_features + 2 * kFrequencies;
    auto fill = [&](Eigen::Index from, Eigen::Index to, Eigen::Index fanIn) {
        const float bound = 1.0f / std::sqrt(float(fanIn));
        std::uniform_real_distribution<float> uniform(-bound, bound);
        for (Eigen::Index i = from; i < to; ++i)
            m_parameters[i] = uniform(rng);
    };
    fill(m_w1, m_w2, in);
    fill(m_w2, m_w3, m_hidden);
    fill(m_w3, m_parameters.size(), m_hidden);
}

RowMatrixXf LogpZoNetwork::run(const RowMatrixXf &x, const Eigen::VectorXf &tau, Cache &c) const
{
    const Eigen::Index n = x.rows(), in = m_features + 2 * kFrequencies;
    c.input.resize(n, in);
    c.input.leftCols(m_features) = x;
    // Sinusoidal time features: tau enters at several scales, so the field can change quickly
    // near tau = 0, where the score reads it.
    for (int k = 0; k < kFrequencies; ++k) {
        const Eigen::ArrayXf phase = (kPi * float(1 << k)) * tau.array();
        c.input.col(m_features + 2 * k) = phase.sin().matrix();
        c.input.col(m_features + 2 * k + 1) = phase.cos().matrix();
    }
    const float *p = m_parameters.data();
    c.z1.noalias() = c.input * ConstMatMap(p + m_w1, in, m_hidden);
    c.z1.rowwise() += m_parameters.segment(m_b1, m_hidden).transpose();
    c.a1 = silu(c.z1);
    c.z2.noalias() = c.a1 * ConstMatMap(p + m_w2, m_hidden, m_hidden);
    c.z2.rowwise() += m_parameters.segment(m_b2, m_hidden).transpose();
    c.a2 = silu(c.z2);
    RowMatrixXf v(n, m_features);
    v.noalias() = c.a2 * ConstMatMap(p + m_w3, m_hidden, m_features);
    v.rowwise() += m_parameters.segment(m_b3, m_features).transpose();
    return v;
}

RowMatrixXf LogpZoNetwork::forward(const RowMatrixXf &x, const Eigen::VectorXf &tau)
{
    return run(x, tau, m_cache);
}

RowMatrixXf LogpZoNetwork::velocity(const RowMatrixXf &x, const Eigen::VectorXf &tau) const
{
    Cache cache;
    return run(x, tau, cache);
}

void LogpZoNetwork::backward(const RowMatrixXf &dV, Eigen::VectorXf &gradient)
{
    const Cache &c = m_cache;
    const Eigen::Index in = m_features + 2 * kFrequencies;
    gradient.setZero(m_parameters.size());
    float *g = gradient.data();
    const float *p = m_parameters.data();
    // SiLU'(z) = s (1 + z (1 - s)), s = sigmoid(z).
    auto siluGrad = [](const RowMatrixXf &z) {
        const Eigen::ArrayXXf s = 1.0f / (1.0f + (-z.array()).exp());
        return RowMatrixXf((s * (1.0f + z.array() * (1.0f - s))).matrix());
    };
    MatMap(g + m_w3, m_hidden, m_features).noalias() = c.a2.transpose() * dV;
    gradient.segment(m_b3, m_features) = dV.colwise().sum().transpose();
    RowMatrixXf delta(dV.rows(), m_hidden);
    delta.noalias() = dV * ConstMatMap(p + m_w3, m_hidden, m_features).transpose();
    delta.array() *= siluGrad(c.z2).array();
    MatMap(g + m_w2, m_hidden, m_hidden).noalias() = c.a1.transpose() * delta;
    gradient.segment(m_b2, m_hidden) = delta.colwise().sum().transpose();
    RowMatrixXf delta1(dV.rows(), m_hidden);
    delta1.noalias() = delta * ConstMatMap(p + m_w2, m_hidden, m_hidden).transpose();
    delta1.array() *= siluGrad(c.z1).array();
    MatMap(g + m_w1, in, m_hidden).noalias() = c.input.transpose() * delta1;
    gradient.segment(m_b1, m_hidden) = delta1.colwise().sum().transpose();
}

double flowMatchingLoss(const RowMatrixXf &velocity, const RowMatrixXf &target, RowMatrixXf &dVelocity)
{
    const double n = double(std::max<Eigen::Index>(velocity.rows(), 1));
    dVelocity = velocity - target;
    const double loss = double(dVelocity.squaredNorm()) / n;
    dVelocity *= float(2.0 / n);
    return loss;
}

bool LogpZoModel::fit(const RowMatrixXf &rows, const LogpZoOptions &o)
{
    if (rows.rows() == 0 || rows.cols() == 0)
        throw std::invalid_argument("LogpZO: no training rows");
    m_fitted = false;
    m_lossHistory.clear();
    m_scaler = fitScaler(rows);
    RowMatrixXf data = rows;
    m_scaler.applyTo(data);

    std::mt19937 rng(o.seed);
    m_network = LogpZoNetwork(int(rows.cols()), o.hidden);
    m_network.initialise(rng);
    std::normal_distribution<float> normal;
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<int> order(size_t(data.rows()));
    std::iota(order.begin(), order.end(), 0);
    const int batchRows = std::max(o.batchRows, 1);
    const Eigen::Index f = data.cols();

    AdamOptimizer adam;
    Eigen::VectorXf gradient, tau;
    RowMatrixXf x, z, xTau, target, dV;
    for (int epoch = 0; epoch < o.epochs; ++epoch) {
        std::shuffle(order.begin(), order.end(), rng);
        double epochLoss = 0.0;
        int batches = 0;
        for (size_t start = 0; start < order.size(); start += size_t(batchRows)) {
            if (o.cancel && o.cancel->load())
                return false;
            const Eigen::Index n = Eigen::Index(std::min(order.size() - start, size_t(batchRows)));
            x.resize(n, f);
            z.resize(n, f);
            tau.resize(n);
            for (Eigen::Index r = 0; r < n; ++r) {
                x.row(r) = data.row(order[start + size_t(r)]);
                tau[r] = unit(rng);
                for (Eigen::Index k = 0; k < f; ++k)
                    z(r, k) = normal(rng);
            }
            xTau = x;
            xTau.array().colwise() *= (1.0f - tau.array());
            xTau += (z.array().colwise() * tau.array()).matrix();
            target = z - x;
            const RowMatrixXf v = m_network.forward(xTau, tau);
            epochLoss += flowMatchingLoss(v, target, dV);
            m_network.backward(dV, gradient);
            adam.update(m_network.parameters(), gradient, o.learningRate);
            ++batches;
        }
        m_lossHistory.push_back(epochLoss / std::max(batches, 1));
    }
    m_fitted = true;
    return true;
}

Eigen::VectorXf LogpZoModel::score(const Eigen::Ref<const RowMatrixXf> &rows) const
{
    if (!m_fitted)
        throw std::invalid_argument("LogpZO: scoring with an unfitted model");
    if (rows.cols() != m_network.features())
        throw std::invalid_argument("LogpZO: feature count differs from the training rows'");
    Eigen::VectorXf out(rows.rows());
    // Chunks bound the activations' memory on long feature matrices.
    const Eigen::Index chunk = 4096;
    for (Eigen::Index start = 0; start < rows.rows(); start += chunk) {
        const Eigen::Index n = std::min(chunk, rows.rows() - start);
        RowMatrixXf x = rows.middleRows(start, n);
        m_scaler.applyTo(x);
        const RowMatrixXf v = m_network.velocity(x, Eigen::VectorXf::Zero(n));
        out.segment(start, n) = (x + v).rowwise().squaredNorm();
    }
    return out;
}

bool LogpZoDetector::fit(const RowMatrixXf &successRows, const RowMatrixXf &failureRows, const LogpZoOptions &o)
{
    m_success = LogpZoModel();
    m_failure = LogpZoModel();
    if (!m_success.fit(successRows, o))
        return false;
    if (failureRows.rows() == 0)
        return true;
    // A different stream for the second flow, so the two are not fitted on identical noise.
    LogpZoOptions failure = o;
    failure.seed = o.seed ^ 0x9e3779b9u;
    if (!m_failure.fit(failureRows, failure)) {
        m_success = LogpZoModel();
        return false;
    }
    return true;
}

Eigen::VectorXf LogpZoDetector::score(const Eigen::Ref<const RowMatrixXf> &rows) const
{
    Eigen::VectorXf s = m_success.score(rows);
    if (m_failure.isFitted())
        s -= m_failure.score(rows);
    return s;
}

} // namespace failurespot
