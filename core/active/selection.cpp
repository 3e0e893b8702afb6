#include "selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace failurespot {

QString strategyName(SelectionStrategy s)
{
    switch (s) {
    case SelectionStrategy::Entropy: return QStringLiteral("entropy");
    case SelectionStrategy::LeastConfidence: return QStringLiteral("least-confidence");
    case SelectionStrategy::Margin: return QStringLiteral("margin");
    case SelectionStrategy::Random: return QStringLiteral("random");
    case SelectionStrategy::Diverse: return QStringLiteral("diverse");
    }
    return {};
}

std::optional<SelectionStrategy> parseStrategy(const QString &name)
{
    for (auto s : {SelectionStrategy::Entropy, SelectionStrategy::LeastConfidence, SelectionStrategy::Margin,
                   SelectionStrategy::Random, SelectionStrategy::Diverse})
        if (strategyName(s) == name)
            return s;
    return std::nullopt;
}

double binaryEntropy(double p)
{
    if (p <= 0.0 || p >= 1.0)
        return 0.0;
    return -p * std::log(p) - (1.0 - p) * std::log(1.0 - p);
}

double trajectoryUncertainty(const Eigen::Ref<const Eigen::VectorXf> &p, SelectionStrategy strategy)
{
    if (p.size() == 0)
        return 0.0;
    double sum = 0.0;
    for (Eigen::Index t = 0; t < p.size(); ++t) {
        const double v = p[t];
        switch (strategy) {
        case SelectionStrategy::LeastConfidence: sum += 1.0 - std::max(v, 1.0 - v); break;
        case SelectionStrategy::Margin: sum += 1.0 - std::abs(2.0 * v - 1.0); break;
        default: sum += binaryEntropy(v); break;
        }
    }
    return sum / double(p.size());
}

int selectionBudget(double fraction, int seenTrajectories)
{
    return int(std::floor(fraction * seenTrajectories + 0.5));
}

std::vector<RankedTrajectory> selectTrajectories(const std::vector<Candidate> &candidates, int budget,
                                                 SelectionStrategy strategy, unsigned seed, double diversity)
{
    std::vector<RankedTrajectory> all;
    for (const Candidate &c : candidates)
        all.push_back({c.index, trajectoryUncertainty(c.scores, strategy)});
    budget = std::clamp(budget, 0, int(all.size()));
    if (strategy == SelectionStrategy::Random) {
        std::mt19937 rng(seed);
        for (int i = int(all.size()) - 1; i > 0; --i)
            std::swap(all[size_t(i)], all[size_t(rng() % unsigned(i + 1))]);
        all.resize(size_t(budget));
        return all;
    }
    // Ties keep the caller's order, so rankings are reproducible.
    std::vector<size_t> order(all.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return all[a].uncertainty > all[b].uncertainty; });
    std::vector<RankedTrajectory> out;
    if (strategy != SelectionStrategy::Diverse) {
        for (int k = 0; k < budget; ++k)
            out.push_back(all[order[size_t(k)]]);
        return out;
    }
    double lo = 0.0, hi = 0.0;
    if (!all.empty()) {
        lo = hi = all.front().uncertainty;
        for (const auto &r : all) {
            lo = std::min(lo, r.uncertainty);
            hi = std::max(hi, r.uncertainty);
        }
    }
    const double lambda = diversity * (hi - lo);
    std::vector<Eigen::VectorXf> unit;
    for (const Candidate &c : candidates) {
        const float norm = c.embedding.norm();
        unit.push_back(norm > 0 ? Eigen::VectorXf(c.embedding / norm) : c.embedding);
    }
    std::vector<char> taken(all.size(), 0);
    std::vector<double> similarity(all.size(), 0.0); // max cosine to the picked set
    for (int k = 0; k < budget; ++k) {
        size_t best = all.size();
        double bestScore = -std::numeric_limits<double>::infinity();
        for (size_t i : order) {
            if (taken[i])
                continue;
            const double score = all[i].uncertainty - lambda * similarity[i];
            if (score > bestScore) {
                bestScore = score;
                best = i;
            }
        }
        taken[best] = 1;
        out.push_back(all[best]);
        for (size_t i = 0; i < all.size(); ++i)
            if (!taken[i] && unit[i].size() == unit[best].size() && unit[i].size() > 0)
                similarity[i] = std::max(similarity[i], double(unit[i].dot(unit[best])));
    }
    return out;
}

} // namespace failurespot
