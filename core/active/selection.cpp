#include "selection.h"

#include "active/embeddingclusters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace failurespot {

namespace {

void seededShuffle(std::vector<RankedTrajectory> &v, unsigned seed)
{
    std::mt19937 rng(seed);
    for (int i = int(v.size()) - 1; i > 0; --i)
        std::swap(v[size_t(i)], v[size_t(rng() % unsigned(i + 1))]);
}

// Indices of `all` by U, highest first; ties keep the caller's order, so rankings are reproducible.
std::vector<size_t> byUncertainty(const std::vector<RankedTrajectory> &all)
{
    std::vector<size_t> order(all.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return all[a].uncertainty > all[b].uncertainty; });
    return order;
}

std::vector<RankedTrajectory> diverse(const std::vector<Candidate> &candidates, std::vector<RankedTrajectory> all, int budget,
                                      double diversity)
{
    const std::vector<size_t> order = byUncertainty(all);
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
    std::vector<RankedTrajectory> out;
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
        all[best].score = bestScore;
        all[best].similarity = similarity[best];
        out.push_back(all[best]);
        for (size_t i = 0; i < all.size(); ++i)
            if (!taken[i] && unit[i].size() == unit[best].size() && unit[i].size() > 0)
                similarity[i] = std::max(similarity[i], double(unit[i].dot(unit[best])));
    }
    return out;
}

// Clusters candidates and labeled trajectories together; each pick comes from the cluster with
// the fewest labels (those before the round plus those picked so far), its most uncertain
// member; ties go to the cluster whose best remaining member is more uncertain.
std::vector<RankedTrajectory> stratified(const std::vector<Candidate> &candidates, std::vector<RankedTrajectory> all,
                                         int budget, const SelectionContext &context)
{
    std::vector<Eigen::VectorXf> embeddings;
    for (const Candidate &c : candidates)
        embeddings.push_back(c.embedding);
    embeddings.insert(embeddings.end(), context.labeledEmbeddings.begin(), context.labeledEmbeddings.end());
    const int n = int(embeddings.size());
    const int k = context.clusters > 0 ? context.clusters : std::max(2, int(std::lround(std::sqrt(n / 2.0))));
    const std::vector<int> cluster = clusterEmbeddings(embeddings, k, context.seed);
    const int clusters = cluster.empty() ? 0 : *std::max_element(cluster.begin(), cluster.end()) + 1;
    std::vector<int> labels(size_t(clusters), 0);
    for (size_t i = candidates.size(); i < cluster.size(); ++i)
        ++labels[size_t(cluster[i])];
    std::vector<std::vector<size_t>> members(static_cast<size_t>(clusters)); // by U, highest first
    for (size_t i : byUncertainty(all))
        members[size_t(cluster[i])].push_back(i);
    std::vector<size_t> next(size_t(clusters), 0);
    std::vector<int> asked = labels;
    std::vector<RankedTrajectory> out;
    for (int pick = 0; pick < budget; ++pick) {
        int best = -1;
        for (int c = 0; c < clusters; ++c) {
            if (next[size_t(c)] >= members[size_t(c)].size())
                continue;
            if (best < 0 || asked[size_t(c)] < asked[size_t(best)] ||
                (asked[size_t(c)] == asked[size_t(best)] &&
                 all[members[size_t(c)][next[size_t(c)]]].uncertainty > all[members[size_t(best)][next[size_t(best)]]].uncertainty))
                best = c;
        }
        RankedTrajectory r = all[members[size_t(best)][next[size_t(best)]++]];
        r.cluster = best;
        r.clusterLabels = asked[size_t(best)]++;
        out.push_back(r);
    }
    return out;
}

// The top of the entropy ranking for the exploitation share, then seeded random draws from the rest.
std::vector<RankedTrajectory> mixed(std::vector<RankedTrajectory> all, int budget, const SelectionContext &context)
{
    const double explore = 1.0 - std::clamp(context.progress, 0.0, 1.0);
    const int random = std::clamp(int(std::lround(explore * budget)), 0, budget);
    std::vector<RankedTrajectory> ranked;
    for (size_t i : byUncertainty(all))
        ranked.push_back(all[i]);
    std::vector<RankedTrajectory> out(ranked.begin(), ranked.begin() + (budget - random));
    std::vector<RankedTrajectory> rest(ranked.begin() + (budget - random), ranked.end());
    seededShuffle(rest, context.seed);
    for (int k = 0; k < random; ++k) {
        rest[size_t(k)].explored = true;
        out.push_back(rest[size_t(k)]);
    }
    return out;
}

} // namespace

const std::vector<SelectionStrategy> &allStrategies()
{
    static const std::vector<SelectionStrategy> all = {
        SelectionStrategy::Entropy, SelectionStrategy::Random,       SelectionStrategy::LeastConfidence,
        SelectionStrategy::Margin,  SelectionStrategy::Diverse,      SelectionStrategy::OnsetEntropy,
        SelectionStrategy::Stratified, SelectionStrategy::Mixed, SelectionStrategy::EntropyPerSecond,
        SelectionStrategy::Auto};
    return all;
}

SelectionStrategy defaultStrategy()
{
    // The measured winner of the label-efficiency study (docs/results.md, "Label efficiency"):
    // the highest seen area on 12 of its 14 (dataset, start) tables and never below random
    // beyond its interval on any, the real SO-101 and RoboCasa data included; auto, also never
    // below random, had a lower area everywhere.
    return SelectionStrategy::Stratified;
}

QString strategyName(SelectionStrategy s)
{
    switch (s) {
    case SelectionStrategy::Entropy: return QStringLiteral("entropy");
    case SelectionStrategy::LeastConfidence: return QStringLiteral("least-confidence");
    case SelectionStrategy::Margin: return QStringLiteral("margin");
    case SelectionStrategy::Random: return QStringLiteral("random");
    case SelectionStrategy::Diverse: return QStringLiteral("diverse");
    case SelectionStrategy::OnsetEntropy: return QStringLiteral("onset-entropy");
    case SelectionStrategy::Stratified: return QStringLiteral("stratified");
    case SelectionStrategy::Mixed: return QStringLiteral("mixed");
    case SelectionStrategy::EntropyPerSecond: return QStringLiteral("entropy-per-second");
    case SelectionStrategy::Auto: return QStringLiteral("auto");
    }
    return {};
}

QString strategyDescription(SelectionStrategy s)
{
    switch (s) {
    case SelectionStrategy::Entropy: return QStringLiteral("mean binary entropy of p_t (the paper's)");
    case SelectionStrategy::LeastConfidence: return QStringLiteral("mean of 1 - max(p_t, 1 - p_t)");
    case SelectionStrategy::Margin: return QStringLiteral("mean of 1 - |2 p_t - 1|");
    case SelectionStrategy::Random: return QStringLiteral("a seeded shuffle");
    case SelectionStrategy::Diverse: return QStringLiteral("entropy minus similarity to those ranked above");
    case SelectionStrategy::OnsetEntropy: return QStringLiteral("entropy of the predicted onset time (or no onset)");
    case SelectionStrategy::Stratified: return QStringLiteral("most uncertain per cluster of trajectories, fewest labels first");
    case SelectionStrategy::Mixed: return QStringLiteral("random at first, entropy as labels grow");
    case SelectionStrategy::EntropyPerSecond: return QStringLiteral("mean entropy per predicted second of annotator time");
    case SelectionStrategy::Auto: return QStringLiteral("a bandit over strategies, rewarded by what each round teaches on the audit labels");
    }
    return {};
}

std::optional<SelectionStrategy> parseStrategy(const QString &name)
{
    for (SelectionStrategy s : allStrategies())
        if (strategyName(s) == name)
            return s;
    return std::nullopt;
}

QStringList strategyNames()
{
    QStringList names;
    for (SelectionStrategy s : allStrategies())
        names << strategyName(s);
    return names;
}

double binaryEntropy(double p)
{
    if (p <= 0.0 || p >= 1.0)
        return 0.0;
    return -p * std::log(p) - (1.0 - p) * std::log(1.0 - p);
}

double onsetEntropy(const Eigen::Ref<const Eigen::VectorXf> &p)
{
    if (p.size() == 0)
        return 0.0;
    double before = 0.0, h = 0.0;
    auto add = [&h](double mass) {
        if (mass > 0.0)
            h -= mass * std::log(mass);
    };
    for (Eigen::Index t = 0; t < p.size(); ++t) {
        const double f = std::max(before, std::clamp(double(p[t]), 0.0, 1.0));
        add(f - before);
        before = f;
    }
    add(1.0 - before);
    return h / std::log(double(p.size()) + 1.0);
}

double trajectoryUncertainty(const Eigen::Ref<const Eigen::VectorXf> &p, SelectionStrategy strategy)
{
    if (p.size() == 0)
        return 0.0;
    if (strategy == SelectionStrategy::OnsetEntropy)
        return onsetEntropy(p);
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
                                                 SelectionStrategy strategy, const SelectionContext &context)
{
    if (strategy == SelectionStrategy::Auto)
        strategy = context.autoArm == SelectionStrategy::Auto ? SelectionStrategy::Entropy : context.autoArm;
    std::vector<RankedTrajectory> all;
    for (const Candidate &c : candidates) {
        const double u = trajectoryUncertainty(c.scores, strategy);
        all.push_back({c.index, u, u});
    }
    budget = std::clamp(budget, 0, int(all.size()));
    if (strategy == SelectionStrategy::EntropyPerSecond) {
        // Expected gain per second: U_i over the trajectory's predicted cost, so of two equally
        // uncertain trajectories the shorter one (cheaper to watch) is asked first.
        for (size_t k = 0; k < all.size(); ++k) {
            all[k].cost = std::max(1e-6, candidates[k].cost);
            all[k].score = all[k].uncertainty / all[k].cost;
        }
        std::vector<size_t> order(all.size());
        std::iota(order.begin(), order.end(), size_t(0));
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return all[a].score > all[b].score; });
        std::vector<RankedTrajectory> out;
        for (int k = 0; k < budget; ++k)
            out.push_back(all[order[size_t(k)]]);
        return out;
    }
    switch (strategy) {
    case SelectionStrategy::Random:
        seededShuffle(all, context.seed);
        all.resize(size_t(budget));
        for (RankedTrajectory &r : all)
            r.explored = true;
        return all;
    case SelectionStrategy::Diverse: return diverse(candidates, std::move(all), budget, context.diversity);
    case SelectionStrategy::Stratified: return stratified(candidates, std::move(all), budget, context);
    case SelectionStrategy::Mixed: return mixed(std::move(all), budget, context);
    default: break;
    }
    std::vector<RankedTrajectory> out;
    const std::vector<size_t> order = byUncertainty(all);
    for (int k = 0; k < budget; ++k)
        out.push_back(all[order[size_t(k)]]);
    return out;
}

} // namespace failurespot
