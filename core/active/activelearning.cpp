#include "activelearning.h"

#include <cmath>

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

std::vector<ActiveLearningRound> runActiveLearning(const Detector &pretrained, const TrainingSet &pool,
                                                   const std::vector<char> &initiallyLabeled,
                                                   const ActiveLearningOptions &options, const ProgressCallback &progress,
                                                   const RoundCallback &onRound)
{
    std::vector<ActiveLearningRound> rounds;
    std::vector<char> labeled = initiallyLabeled;
    labeled.resize(size_t(pool.trajectories()), 0);
    std::vector<int> proposable = options.candidates;
    if (proposable.empty())
        for (int i = 0; i < pool.trajectories(); ++i)
            proposable.push_back(i);
    auto rowsOf = [&](int i) { return pool.features->middleRows(pool.offsets[size_t(i)], pool.offsets[size_t(i) + 1] - pool.offsets[size_t(i)]); };
    std::vector<Eigen::VectorXf> embedding(size_t(pool.trajectories()));
    for (int i : proposable)
        embedding[size_t(i)] = rowsOf(i).colwise().mean().transpose();
    const int total = options.schedule.empty() ? 0 : options.schedule.back();
    int have = 0;
    Detector current = pretrained;
    const int count = int(options.schedule.size());
    for (int r = 1; r <= count; ++r) {
        if (!reportProgress(progress, r - 1, count, QStringLiteral("active learning round")))
            throw Cancelled{};
        std::vector<Candidate> candidates;
        std::vector<int> open;
        SelectionContext context;
        context.seed = options.seed * 7919u + unsigned(r);
        context.progress = total > 0 ? double(have) / total : 1.0;
        for (int i : proposable) {
            if (labeled[size_t(i)]) {
                context.labeledEmbeddings.push_back(embedding[size_t(i)]);
                continue;
            }
            open.push_back(i);
            if (!options.picker)
                candidates.push_back({i, current.probabilities(rowsOf(i)), embedding[size_t(i)]});
        }
        const int budget = options.schedule[size_t(r - 1)] - have;
        ActiveLearningRound round;
        round.round = r;
        if (options.picker) {
            for (int i : options.picker(open, budget))
                round.picked.push_back({i, 0.0, 0.0});
        } else {
            round.picked = selectTrajectories(candidates, budget, options.strategy, context);
        }
        for (const RankedTrajectory &p : round.picked)
            labeled[size_t(p.index)] = 1;
        have += int(round.picked.size());
        TrainingSet set = pool;
        set.labeled = labeled;
        TrainingOptions training = options.training;
        training.seed = options.training.seed + unsigned(r);
        const Detector &start = options.fromStartEachRound ? pretrained : current;
        round.detector = trainDetector(start.config, LabelSource::Timestamp, set, nullptr, training, {}, &start).detector;
        current = round.detector;
        rounds.push_back(std::move(round));
        if (onRound && !onRound(rounds.back()))
            break;
    }
    reportProgress(progress, count, count, QStringLiteral("active learning round"));
    return rounds;
}

} // namespace failurespot
