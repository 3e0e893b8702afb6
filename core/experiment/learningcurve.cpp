#include "learningcurve.h"

#include "experiment/experimentevaluation.h"

#include "active/activelearning.h"

#include <algorithm>

namespace failurespot {

QStringList defaultCurveStrategies()
{
    return strategyNames() << kOracleStrategy;
}

CurvePoint evaluateCurvePoint(const DatasetArrays &data, const ExperimentSplit &split, const Detector &detector, int labels,
                              const std::vector<int> &audit, unsigned seed)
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
    if (!audit.empty()) {
        std::vector<Eigen::VectorXf> auditScores, auditLabels;
        for (int i : audit) {
            auditScores.push_back(detector.score(data.features.trajectory(i)));
            auditLabels.push_back(data.groundTruth.segment(data.features.offsets[size_t(i)], data.rows(i)));
        }
        p.auditEstimate = auditTimestampAuroc(auditScores, auditLabels, seed * 131u + unsigned(labels));
    }
    return p;
}

std::vector<CurvePoint> runLearningCurve(const DatasetArrays &data, const ExperimentSplit &split, const Detector &start,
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
    al.auditShare = plan.auditShare;
    al.cost.resize(data.failed.size(), 0.0);
    for (size_t i = 0; i < data.failed.size(); ++i)
        al.cost[i] = plan.cost.seconds(data.rows(int(i))); // before labeling: the whole trajectory is watched
    std::vector<CurvePoint> points{startPoint};
    int labels = 0;
    double seconds = 0.0;
    runActiveLearning(start, pool, {}, al, {}, [&](const ActiveLearningRound &round) {
        labels += int(round.picked.size() + round.audit.size());
        for (const RankedTrajectory &r : round.picked)
            seconds += al.cost[size_t(r.index)];
        for (int i : round.audit)
            seconds += al.cost[size_t(i)];
        CurvePoint p = evaluateCurvePoint(data, split, round.detector, labels, round.auditSoFar, seed);
        p.audit = int(round.auditSoFar.size());
        p.minutes = seconds / 60.0;
        p.arm = strategy == kOracleStrategy ? strategy : strategyName(round.arm);
        p.reward = round.reward;
        points.push_back(p);
        return !(options.cancel && options.cancel->load());
    });
    if (options.cancel && options.cancel->load())
        throw Cancelled{};
    return points;
}

} // namespace failurespot
