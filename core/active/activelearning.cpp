#include "activelearning.h"

namespace failurespot {

std::vector<ActiveLearningRound> runActiveLearning(const Detector &pretrained, const TrainingSet &pool,
                                                   const std::vector<char> &initiallyLabeled,
                                                   const ActiveLearningOptions &options, const ProgressCallback &progress)
{
    std::vector<ActiveLearningRound> rounds;
    std::vector<char> labeled = initiallyLabeled;
    labeled.resize(size_t(pool.trajectories()), 0);
    Detector current = pretrained;
    for (int r = 1; r <= options.rounds; ++r) {
        if (!reportProgress(progress, r - 1, options.rounds, QStringLiteral("active learning round")))
            throw Cancelled{};
        std::vector<Candidate> candidates;
        for (int i = 0; i < pool.trajectories(); ++i) {
            if (labeled[size_t(i)])
                continue;
            const auto rows = pool.features->middleRows(pool.offsets[size_t(i)], pool.offsets[size_t(i) + 1] - pool.offsets[size_t(i)]);
            candidates.push_back({i, current.probabilities(rows), rows.colwise().mean().transpose()});
        }
        ActiveLearningRound round;
        round.round = r;
        round.picked = selectTrajectories(candidates, options.budgetPerRound, options.strategy, options.seed + unsigned(r));
        for (const RankedTrajectory &p : round.picked)
            labeled[size_t(p.index)] = 1;
        TrainingSet set = pool;
        set.labeled = labeled;
        TrainingOptions training = options.training;
        training.seed = options.training.seed + unsigned(r);
        const Detector &start = options.fromStartEachRound ? pretrained : current;
        round.detector = trainDetector(start.config, LabelSource::Timestamp, set, nullptr, training, {}, &start).detector;
        current = round.detector;
        rounds.push_back(std::move(round));
    }
    reportProgress(progress, options.rounds, options.rounds, QStringLiteral("active learning round"));
    return rounds;
}

} // namespace failurespot
