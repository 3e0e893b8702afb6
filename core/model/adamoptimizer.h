#pragma once

#include <Eigen/Core>

#include <cmath>

namespace failurespot {

// Adam (Kingma & Ba) over a flat parameter vector: beta1 0.9, beta2 0.999, eps 1e-8, with bias
// correction, as PyTorch's default. Shared by every trainer of the project.
class AdamOptimizer
{
public:
    void update(Eigen::VectorXf &theta, const Eigen::VectorXf &gradient, float rate)
    {
        if (m_m.size() != theta.size()) {
            m_m = Eigen::VectorXf::Zero(theta.size());
            m_v = Eigen::VectorXf::Zero(theta.size());
        }
        ++m_step;
        const float b1 = 0.9f, b2 = 0.999f, eps = 1e-8f;
        m_m = b1 * m_m + (1.0f - b1) * gradient;
        m_v = b2 * m_v + (1.0f - b2) * gradient.cwiseProduct(gradient);
        const float c1 = 1.0f - std::pow(b1, float(m_step)), c2 = 1.0f - std::pow(b2, float(m_step));
        theta.array() -= rate * (m_m.array() / c1) / ((m_v.array() / c2).sqrt() + eps);
    }

private:
    Eigen::VectorXf m_m, m_v;
    long long m_step = 0;
};

} // namespace failurespot
