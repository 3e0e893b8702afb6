#include "activelearning.h"

#include "active/strategybandit.h"
#include "eval/auditestimate.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace failurespot {

std::vector<int> labelSchedule(int n, double roundFraction, double maxFraction)
{
    std::vector<int> schedule;
    if (n <= 0 || roundFraction <= 0.0)
        return schedule;
    const int last = int(std::floor(maxFraction * n + 0.5));
    for (int k = 1;; ++k) {
        const double share = std::min(k * roundFraction, maxFraction);
        const int labels = std::min(n, int(std::floor(share * n + 0.5)));
        if (labels > (schedule.empty() ? 0 : schedule.back()))
            schedule.push_back(labels);
        if (share >= maxFraction - 1e-12 || labels >= last)
            break;
    }
    return schedule;
}

int auditCount(double share, int labels)
{
    if (share <= 0.0 || labels <= 0)
        return 0;
    return std::clamp(int(std::floor(share * labels + 0.5)), 0, labels);
}

double pooledTimestampAuroc(const Detector &detector, const TrainingSet &pool, const std::vector<int> &which)
{
    std::vector<Eigen::VectorXf> scores, labels;
    for (int i : which) {
        const int from = pool.offsets[size_t(i)], rows = pool.offsets[size_t(i) + 1] - from;
        scores.push_back(detector.score(pool.features->middleRows(from, rows)));
        labels.push_back(pool.targets.segment(from, rows));
    }
    return auditTimestampAuroc(scores, labels, 0, 0).value;
}

namespace {

std::vector<int> auditDrawOrder(const ActiveLearningOptions &options, const std::vector<int> &proposable)
{
    if (!options.auditOrder.empty())
        return options.auditOrder;
    std::vector<int> order = proposable;
    std::mt19937 rng(options.seed * 2246822519u + 3266489917u);
    for (size_t i = order.size(); i > 1; --i) // Fisher-Yates on raw mt19937 output: the same everywhere
        std::swap(order[i - 1], order[size_t(rng() % unsigned(i))]);
    return order;
}

} // namespace

std::vector<ActiveLearningRound> runActiveLearning(const Detector &pretrained, const TrainingSet &pool,
                                                   const std::vector<char> &initiallyLabeled,
                                                   const ActiveLearningOptions &options, const ProgressCallback &progress,
                                                   const RoundCallback &onRound)
{
    std::vector<ActiveLearningRound> rounds;
    std::vector<char> labeled = initiallyLabeled; // trained on
    labeled.resize(size_t(pool.trajectories()), 0);
    std::vector<char> revealed = labeled;         // trained on or audit: never proposed again
    std::vector<int> proposable = options.candidates;
    if (proposable.empty())
        for (int i = 0; i < pool.trajectories(); ++i)
            proposable.push_back(i);
    auto rowsOf = [&](int i) { return pool.features->middleRows(pool.offsets[size_t(i)], pool.offsets[size_t(i) + 1] - pool.offsets[size_t(i)]); };
    std::vector<Eigen::VectorXf> embedding(size_t(pool.trajectories()));
    for (int i : proposable)
        embedding[size_t(i)] = rowsOf(i).colwise().mean().transpose();
    const std::vector<int> auditOrder = options.auditShare > 0.0 ? auditDrawOrder(options, proposable) : std::vector<int>{};
    size_t nextAudit = 0;
    std::vector<int> audits;
    const int total = options.schedule.empty() ? 0 : options.schedule.back();
    const int count = int(options.schedule.size());
    StrategyBandit bandit(StrategyBandit::defaultArms(), count);
    std::mt19937 banditRng(options.seed * 40503u + 977u);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int have = 0; // labels so far, audit included
    Detector current = pretrained;
    for (int r = 1; r <= count; ++r) {
        if (!reportProgress(progress, r - 1, count, QStringLiteral("active learning round")))
            throw Cancelled{};
        ActiveLearningRound round;
        round.round = r;
        const int target = options.schedule[size_t(r - 1)];
        // This round's audit draws first: uniformly random, whatever the strategy would pick.
        const int auditWanted = auditCount(options.auditShare, target) - int(audits.size());
        while (int(round.audit.size()) < auditWanted && nextAudit < auditOrder.size()) {
            const int i = auditOrder[nextAudit++];
            if (revealed[size_t(i)])
                continue;
            revealed[size_t(i)] = 1;
            round.audit.push_back(i);
        }
        audits.insert(audits.end(), round.audit.begin(), round.audit.end());
        round.auditSoFar = audits;
        std::vector<Candidate> candidates;
        std::vector<int> open;
        SelectionContext context;
        context.seed = options.seed * 7919u + unsigned(r);
        context.progress = total > 0 ? double(have) / total : 1.0;
        round.arm = options.strategy;
        int arm = -1;
        if (options.strategy == SelectionStrategy::Auto && !options.picker) {
            arm = bandit.choose(uniform(banditRng));
            round.arm = context.autoArm = bandit.arms()[size_t(arm)];
        }
        for (int i : proposable) {
            if (revealed[size_t(i)]) {
                if (labeled[size_t(i)])
                    context.labeledEmbeddings.push_back(embedding[size_t(i)]);
                continue;
            }
            open.push_back(i);
            if (!options.picker) {
                Candidate c{i, current.probabilities(rowsOf(i)), embedding[size_t(i)]};
                if (!options.cost.empty())
                    c.cost = options.cost[size_t(i)];
                candidates.push_back(std::move(c));
            }
        }
        const int budget = std::max(0, target - have - int(round.audit.size()));
        if (options.picker) {
            for (int i : options.picker(open, budget))
                round.picked.push_back({i, 0.0, 0.0});
        } else {
            round.picked = selectTrajectories(candidates, budget, options.strategy, context);
        }
        for (const RankedTrajectory &p : round.picked)
            labeled[size_t(p.index)] = revealed[size_t(p.index)] = 1;
        have += int(round.picked.size() + round.audit.size());
        TrainingSet set = pool;
        set.labeled = labeled;
        TrainingOptions training = options.training;
        training.seed = options.training.seed + unsigned(r);
        const Detector &start = options.fromStartEachRound ? pretrained : current;
        const bool anyTrained = std::any_of(labeled.begin(), labeled.end(), [](char c) { return c != 0; });
        round.detector = !anyTrained ? start // nothing to train on yet (only audit draws so far)
                                     : trainDetector(start.config, LabelSource::Timestamp, set, nullptr, training, {}, &start).detector;
        if (arm >= 0) {
            // The reward of the round's arm: what its labels changed on the audit labels, both
            // models scored on the same audit trajectories.
            round.auditBefore = pooledTimestampAuroc(current, pool, audits);
            round.auditAfter = pooledTimestampAuroc(round.detector, pool, audits);
            round.reward = StrategyBandit::rewardFor(round.auditBefore, round.auditAfter);
            bandit.update(arm, round.reward);
        }
        current = round.detector;
        rounds.push_back(std::move(round));
        if (onRound && !onRound(rounds.back()))
            break;
    }
    reportProgress(progress, count, count, QStringLiteral("active learning round"));
    return rounds;
}

} // namespace failurespot
