#pragma once

#include "active/selection.h"

#include <QString>

#include <vector>

namespace failurespot {

// The `auto` queue order: an adversarial bandit (EXP3, Auer et al. 2002) over a few selection
// strategies, as active learning by learning (Hsu and Lin 2015) does with its experts. Each
// round one arm is drawn with probability p_a = (1 - gamma) w_a / sum(w) + gamma / K; the round's
// picks come from that strategy; the reward is what the round's labels taught the detector, as
// measured on the audit labels (random draws, never trained on): the change of the audit
// timestamp AUROC from the model before the round to the model after it, both scored on the same
// audit labels, mapped to [0, 1] by 0.5 + kRewardScale * delta (clamped). The chosen arm's weight
// is multiplied by exp(gamma * (reward / p_a) / K), so a strategy that does not help loses its
// share and random, one of the arms, keeps it (docs/method.md, "The auto order").
class StrategyBandit
{
public:
    // gamma <= 0: the EXP3 tuning for `horizon` rounds, min(1, sqrt(K ln K / ((e - 1) horizon))).
    explicit StrategyBandit(std::vector<SelectionStrategy> arms = defaultArms(), int horizon = 16, double gamma = 0.0);

    static const std::vector<SelectionStrategy> &defaultArms(); // entropy, stratified, onset entropy, random
    static constexpr double kRewardScale = 5.0;                 // a 0.1 AUROC gain is the full reward
    static double rewardFor(double aurocBefore, double aurocAfter); // 0.5 when either is NaN

    const std::vector<SelectionStrategy> &arms() const { return m_arms; }
    std::vector<double> probabilities() const;
    double gamma() const { return m_gamma; }

    // The arm for a round from a uniform draw u in [0, 1) (the caller's seeded generator), so a
    // replay of the same draws gives the same arms.
    int choose(double u) const;
    // Records the reward in [0, 1] of `arm`, drawn with the probabilities of before this call.
    void update(int arm, double reward);
    int rounds() const { return m_rounds; }
    // One line for the Model tab and the outputs: each arm's share.
    QString describe() const;

private:
    std::vector<SelectionStrategy> m_arms;
    std::vector<double> m_logWeights;
    double m_gamma = 0.1;
    int m_rounds = 0;
};

} // namespace failurespot
