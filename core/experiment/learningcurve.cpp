#include "learningcurve.h"

#include "experiment/experimentevaluation.h"

#include "active/activelearning.h"

#include <algorithm>

namespace failurespot {

QStringList defaultCurveStrategies()
{
    return strategyNames() << kOracleStrategy;
}

CurvePoint evaluateCurvePoint(const ExperimentData &data, const ExperimentSplit &split, const Detector &detector, int labels)
{
    std::map<int, Eigen::VectorXf> scores;
    for (const std::vector<int> *ids : {&split.seenEval, &split.unseenEval})
        for (int i : *ids)
            scores[i] = detector.score(data.features.trajectory(i));
    const std::vector<ConformalBand> bands = seenSuccessBands(data, split, scores, {0.1});
    CurvePoint p;
    p.labels = labels;
    for (auto [ids, metrics] : {std::pair{&split.seenEval, &p.seen}, std::pair{&split.unseenEval, &p.unseen}}) {
        const DetectionMetrics m = evaluateDetection(evaluatedTrajectories(data, *ids, scores), data.taskMinSteps, bands);
        metrics->timestampAuroc = m.timestampAuroc;
        metrics->trajectoryAuroc = m.trajectoryAuroc;
        if (!m.perAlpha.empty()) {
            metrics->balancedAccuracy = m.perAlpha.front().balancedAccuracy;
            metrics->detectionDelay = m.perAlpha.front().meanDetectedOnset - m.perAlpha.front().meanAnnotatedOnset;
        }
    }
    return p;
}

std::vector<CurvePoint> runLearningCurve(const ExperimentData &data, const ExperimentSplit &split, const Detector &start,
                                         const CurvePoint &startPoint, const QString &strategy, const std::vector<int> &schedule,
                                         const LearningCurvePlan &plan, unsigned seed)
{
    TrainingSet pool;
    pool.features = &data.features.rows;
    pool.offsets = data.features.offsets;
    pool.targets = data.groundTruth;
    pool.failed = data.failed;
    pool.labeled.assign(data.failed.size(), 0);
    ExperimentOptions options = plan.options;
    options.seed = seed;
    ActiveLearningOptions al;
    al.schedule = schedule;
    al.candidates = split.train;
    al.training = fineTuneOptions(start.config.kind, options);
    al.fromStartEachRound = !plan.warmStart;
    al.seed = seed;
    if (strategy == kOracleStrategy) {
        al.picker = [&data](const std::vector<int> &open, int count) {
            std::vector<int> order;
            for (int pass = 1; pass >= 0; --pass)
                for (int i : open)
                    if (data.failed[size_t(i)] == pass)
                        order.push_back(i);
            order.resize(std::min(order.size(), size_t(std::max(0, count))));
            return order;
        };
    } else {
        al.strategy = *parseStrategy(strategy);
    }
    std::vector<CurvePoint> points{startPoint};
    int labels = 0;
    runActiveLearning(start, pool, {}, al, {}, [&](const ActiveLearningRound &round) {
        labels += int(round.picked.size());
        points.push_back(evaluateCurvePoint(data, split, round.detector, labels));
        return !(options.cancel && options.cancel->load());
    });
    if (options.cancel && options.cancel->load())
        throw Cancelled{};
    return points;
}

} // namespace failurespot
