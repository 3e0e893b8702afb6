#include "learningcurve.h"

#include "experiment/jsonfiles.h"
#include "experiment/curvelabels.h"
#include "experiment/experimentevaluation.h"
#include "experiment/experimentrunner.h"
#include "experiment/learningcurvereport.h"
#include "experiment/learningcurvesummary.h"

#include "active/activelearning.h"
#include "data/dataerror.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <algorithm>

namespace failurespot {

namespace {

QJsonObject metricsJson(const CurveMetrics &m)
{
    return {{QStringLiteral("timestamp_auroc"), jsonNumber(m.timestampAuroc)},
            {QStringLiteral("trajectory_auroc"), jsonNumber(m.trajectoryAuroc)},
            {QStringLiteral("balanced_accuracy"), jsonNumber(m.balancedAccuracy)},
            {QStringLiteral("detection_delay"), jsonNumber(m.detectionDelay)}};
}

QJsonObject pointJson(const CurvePoint &p)
{
    return {{QStringLiteral("labels"), p.labels}, {QStringLiteral("seen"), metricsJson(p.seen)}, {QStringLiteral("unseen"), metricsJson(p.unseen)}};
}

QJsonArray intArray(const std::vector<int> &v)
{
    QJsonArray a;
    for (int x : v)
        a.append(x);
    return a;
}

// A finished curve, or an empty object when the file is missing, corrupt or from another plan.
QJsonObject readCell(const QString &path, const std::vector<int> &schedule, bool warmStart, const QString &labels)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QJsonObject cell = QJsonDocument::fromJson(f.readAll()).object();
    if (cell.value(QStringLiteral("schedule")).toArray() != intArray(schedule) ||
        cell.value(QStringLiteral("warm_start")).toBool() != warmStart ||
        cell.value(QStringLiteral("labels_digest")).toString() != labels ||
        cell.value(QStringLiteral("points")).toArray().size() != qsizetype(schedule.size() + 1))
        return {};
    return cell;
}

void validate(const LearningCurvePlan &plan)
{
    const QString where = plan.outputDir;
    if (plan.strategies.isEmpty())
        throw DataError(where, QString(), QStringLiteral("--strategies"), QStringLiteral("no strategy given"));
    for (const QString &s : plan.strategies)
        if (s != kOracleStrategy && !parseStrategy(s))
            throw DataError(where, QString(), QStringLiteral("--strategies"),
                            QStringLiteral("unknown strategy '%1' (known: %2, %3)").arg(s, strategyNames().join(QStringLiteral(", ")), kOracleStrategy));
    if (!(plan.maxFraction > 0.0 && plan.maxFraction <= 1.0))
        throw DataError(where, QString(), QStringLiteral("--max-budget"),
                        QStringLiteral("the last budget must be a share in (0, 1] of the training trajectories (at most 100 %), got %1").arg(plan.maxFraction));
    if (!(plan.roundFraction > 0.0 && plan.roundFraction <= plan.maxFraction))
        throw DataError(where, QString(), QStringLiteral("--round-budget"),
                        QStringLiteral("the budget per round must lie in (0, %1], got %2").arg(plan.maxFraction).arg(plan.roundFraction));
    if (plan.seeds < 1 || plan.starts.empty() || plan.datasets.isEmpty())
        throw DataError(where, QString(), QString(), QStringLiteral("needs at least one dataset, start and seed"));
}

void requireGroundTruth(const RolloutDataset &dataset)
{
    for (const TrajectoryInfo &t : dataset.trajectories())
        if (!t.hasGroundTruth)
            throw DataError(dataset.info().path, t.key, QStringLiteral("gt_t_dev"),
                            QStringLiteral("learning curves reveal per-timestep ground truth (gt_t_dev, gt_t_rec) as the "
                                           "annotator's labels, and this trajectory has none; to use human labels instead, "
                                           "give their label database (--labels DB)"));
}

} // namespace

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

QJsonObject runLearningCurves(const LearningCurvePlan &plan, const ProgressCallback &progress)
{
    validate(plan);
    std::vector<std::unique_ptr<RolloutDataset>> datasets;
    if (!plan.labelDatabase.isEmpty() && !plan.labelDatabase.contains(QLatin1String("://")) && !QFileInfo::exists(plan.labelDatabase))
        throw DataError(plan.labelDatabase, QString(), QStringLiteral("--labels"), QStringLiteral("no such label database"));
    for (const QString &path : plan.datasets) {
        datasets.push_back(openRolloutDataset(path));
        if (plan.labelDatabase.isEmpty())
            requireGroundTruth(*datasets.back());
    }
    QDir out(QFileInfo(plan.outputDir).absoluteFilePath());
    if (!out.mkpath(QStringLiteral(".")))
        throw DataError(plan.outputDir, QString(), QString(), QStringLiteral("cannot create the output folder"));
    const long long total = (long long)datasets.size() * (long long)plan.starts.size() * plan.seeds * plan.strategies.size();
    long long done = 0;
    QJsonObject byDataset;
    QJsonArray order;
    for (const auto &dataset : datasets) {
        const QString name = experimentDatasetName(*dataset, ExperimentFeatures::Policy);
        order.append(name);
        ExperimentData data = loadExperimentData(*dataset, {}, false);
        const CurveLabels labels = applyCurveLabels(*dataset, data, plan.labelDatabase);
        QJsonObject entry{{QStringLiteral("path"), dataset->info().path}, {QStringLiteral("labels"), labels.source}};
        auto knownOnly = [&labels](std::vector<int> &ids) {
            ids.erase(std::remove_if(ids.begin(), ids.end(), [&](int i) { return !labels.known[size_t(i)]; }), ids.end());
        };
        QJsonObject byStart;
        for (FineTuneStart wanted : plan.starts) {
            FineTuneStart start = wanted;
            if (wanted == FineTuneStart::Weak && !data.hasActionSignals) {
                start = FineTuneStart::TrajectoryLabels;
                entry.insert(QStringLiteral("note"), QStringLiteral("no weak-supervision inputs (neither chunks nor the chunk_mse/action_norm "
                                                                    "signals): the curves start from the trajectory-label detector"));
            }
            const QString startName = fineTuneStartName(start);
            QJsonObject curves = byStart.value(startName).toObject().value(QStringLiteral("curves")).toObject();
            for (int seed = 0; seed < plan.seeds; ++seed) {
                ExperimentSplit split = makeExperimentSplit(*dataset, unsigned(seed));
                for (std::vector<int> *ids : {&split.train, &split.seenEval, &split.unseenEval})
                    knownOnly(*ids);
                const std::vector<int> schedule = labelSchedule(int(split.train.size()), plan.roundFraction, plan.maxFraction);
                std::optional<Detector> startModel;
                CurvePoint startPoint;
                for (const QString &strategy : plan.strategies) {
                    if (!reportProgress(progress, done, total, QStringLiteral("%1 %2 %3 seed %4").arg(name, startName, strategy).arg(seed)))
                        throw Cancelled{};
                    ++done;
                    const QString path = out.filePath(QStringLiteral("cells/%1/learning-curve/%2/%3/seed%4.json").arg(name, startName, strategy).arg(seed));
                    QJsonObject cell = readCell(path, schedule, plan.warmStart, labels.digest);
                    if (cell.isEmpty()) {
                        QElapsedTimer clock;
                        clock.start();
                        ExperimentOptions options = plan.options;
                        options.seed = unsigned(seed);
                        if (!startModel) {
                            startModel = startingDetector(start, DetectorKind::Mlp, data, split, options);
                            startPoint = evaluateCurvePoint(data, split, *startModel, 0);
                        }
                        QJsonArray points;
                        for (const CurvePoint &p : runLearningCurve(data, split, *startModel, startPoint, strategy, schedule, plan, unsigned(seed)))
                            points.append(pointJson(p));
                        cell = {{QStringLiteral("schedule"), intArray(schedule)}, {QStringLiteral("warm_start"), plan.warmStart},
                                {QStringLiteral("pool"), int(split.train.size())}, {QStringLiteral("points"), points},
                                {QStringLiteral("labels_digest"), labels.digest},
                                {QStringLiteral("seconds"), clock.elapsed() / 1000.0}};
                        QDir().mkpath(QFileInfo(path).absolutePath());
                        writeJsonFile(path, cell);
                    }
                    QJsonObject seeds = curves.value(strategy).toObject();
                    seeds.insert(QString::number(seed), cell);
                    curves.insert(strategy, seeds);
                }
            }
            byStart.insert(startName, QJsonObject{{QStringLiteral("curves"), curves}});
        }
        entry.insert(QStringLiteral("starts"), byStart);
        byDataset.insert(name, entry);
    }
    reportProgress(progress, total, total, QStringLiteral("done"));
    QJsonObject results{{QStringLiteral("datasets"), byDataset}, {QStringLiteral("dataset_order"), order},
                        {QStringLiteral("seeds"), plan.seeds}, {QStringLiteral("round_fraction"), plan.roundFraction},
                        {QStringLiteral("max_fraction"), plan.maxFraction}, {QStringLiteral("warm_start"), plan.warmStart}};
    summariseLearningCurves(results);
    writeJsonFile(out.filePath(QStringLiteral("learning-curves.json")), results);
    QSaveFile md(out.filePath(QStringLiteral("learning-curves.md")));
    if (md.open(QIODevice::WriteOnly | QIODevice::Text)) {
        md.write(learningCurveMarkdown(results).toUtf8());
        md.commit();
    }
    return results;
}

} // namespace failurespot
