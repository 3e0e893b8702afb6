#include "strategybandit.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace failurespot {

StrategyBandit::StrategyBandit(std::vector<SelectionStrategy> arms, int horizon, double gamma)
    : m_arms(std::move(arms))
{
    if (m_arms.empty())
        m_arms = defaultArms();
    m_logWeights.assign(m_arms.size(), 0.0);
    const double k = double(m_arms.size());
    m_gamma = gamma > 0.0 ? std::min(1.0, gamma)
                          : std::min(1.0, std::sqrt(k * std::log(std::max(2.0, k)) / ((std::exp(1.0) - 1.0) * std::max(1, horizon))));
}

const std::vector<SelectionStrategy> &StrategyBandit::defaultArms()
{
    // One arm per family: per-step uncertainty, coverage of the feature space, uncertainty of
    // the onset, and exploration (random, so the bandit can always fall back on it).
    static const std::vector<SelectionStrategy> arms = {SelectionStrategy::Entropy, SelectionStrategy::Stratified,
                                                        SelectionStrategy::OnsetEntropy, SelectionStrategy::Random};
    return arms;
}

double StrategyBandit::rewardFor(double aurocBefore, double aurocAfter)
{
    if (!std::isfinite(aurocBefore) || !std::isfinite(aurocAfter))
        return 0.5;
    return std::clamp(0.5 + kRewardScale * (aurocAfter - aurocBefore), 0.0, 1.0);
}

std::vector<double> StrategyBandit::probabilities() const
{
    const double top = *std::max_element(m_logWeights.begin(), m_logWeights.end());
    std::vector<double> w(m_logWeights.size());
    double sum = 0.0;
    for (size_t a = 0; a < w.size(); ++a)
        sum += (w[a] = std::exp(m_logWeights[a] - top));
    const double k = double(w.size());
    for (double &p : w)
        p = (1.0 - m_gamma) * p / sum + m_gamma / k;
    return w;
}

int StrategyBandit::choose(double u) const
{
    const std::vector<double> p = probabilities();
    double cumulative = 0.0;
    for (size_t a = 0; a < p.size(); ++a) {
        cumulative += p[a];
        if (u < cumulative)
            return int(a);
    }
    return int(p.size()) - 1;
}

void StrategyBandit::update(int arm, double reward)
{
    if (arm < 0 || arm >= int(m_arms.size()))
        return;
    const double p = probabilities()[size_t(arm)];
    const double estimate = std::clamp(reward, 0.0, 1.0) / p; // importance-weighted, unbiased
    m_logWeights[size_t(arm)] += m_gamma * estimate / double(m_arms.size());
    ++m_rounds;
}

QString StrategyBandit::describe() const
{
    const std::vector<double> p = probabilities();
    QStringList parts;
    for (size_t a = 0; a < p.size(); ++a)
        parts << QStringLiteral("%1 %2 %").arg(strategyName(m_arms[a])).arg(100.0 * p[a], 0, 'f', 0);
    return parts.join(QStringLiteral(", "));
}

} // namespace failurespot
