#include "learningcurverunner.h"

#include "experiment/cellprogress.h"
#include "experiment/curvelabels.h"
#include "experiment/experimentcells.h"
#include "experiment/experimentmanifest.h"
#include "experiment/experimentsplit.h"
#include "experiment/jsonfiles.h"
#include "experiment/learningcurvereport.h"
#include "experiment/learningcurvesummary.h"
#include "experiment/loadonce.h"

#include "active/activelearning.h"
#include "data/dataerror.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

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
    QJsonObject o{{QStringLiteral("labels"), p.labels}, {QStringLiteral("audit"), p.audit}, {QStringLiteral("minutes"), p.minutes},
                  {QStringLiteral("seen"), metricsJson(p.seen)}, {QStringLiteral("unseen"), metricsJson(p.unseen)}};
    if (p.auditEstimate.n > 0)
        o.insert(QStringLiteral("audit_estimate"),
                 QJsonObject{{QStringLiteral("timestamp_auroc"), jsonNumber(p.auditEstimate.value)}, {QStringLiteral("low"), jsonNumber(p.auditEstimate.low)},
                             {QStringLiteral("high"), jsonNumber(p.auditEstimate.high)}, {QStringLiteral("trajectories"), p.auditEstimate.n}});
    if (!p.arm.isEmpty())
        o.insert(QStringLiteral("arm"), p.arm);
    if (std::isfinite(p.reward))
        o.insert(QStringLiteral("reward"), p.reward);
    return o;
}

QJsonArray intArray(const std::vector<int> &v)
{
    QJsonArray a;
    for (int x : v)
        a.append(x);
    return a;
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
    if (plan.revealOutcomes && !plan.labelDatabase.isEmpty())
        throw DataError(where, QString(), QStringLiteral("--reveal"), QStringLiteral("outcomes are revealed from the files: give either --reveal outcomes or --labels"));
    if (!(plan.auditShare >= 0.0 && plan.auditShare < 1.0))
        throw DataError(where, QString(), QStringLiteral("--audit-share"),
                        QStringLiteral("the audit share must lie in [0, 1), got %1").arg(plan.auditShare));
    if (plan.strategies.contains(strategyName(SelectionStrategy::Auto)) && plan.auditShare <= 0.0)
        throw DataError(where, QString(), QStringLiteral("--audit-share"),
                        QStringLiteral("the auto order learns from the audit labels: give an audit share above 0"));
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

// One dataset, loaded with its labels, and the starts its curves use.
struct CurveSource
{
    std::unique_ptr<RolloutDataset> dataset;
    QString name;
    DatasetArrays data;
    CurveLabels labels;
    std::vector<FineTuneStart> starts; // the plan's, weak replaced where the file has no weak inputs
    QString note;
    bool singleTask = false;           // one task: rollouts split, unseen not applicable
};

// The curves one job computes: one start model, then these strategies.
struct CurveGroup
{
    size_t source = 0;
    FineTuneStart start = FineTuneStart::Weak;
    int seed = 0;
    std::vector<QString> strategies;
};

// Bumped when auditTimestampAuroc's interval changes, so kept cells get the new estimates
// (2: stratified, expanded percentile bootstrap, at least 2 audits of each class).
constexpr int kAuditEstimatorVersion = 2;

QJsonObject costJson(const AnnotationCostModel &cost)
{
    return {{QStringLiteral("fixed_seconds"), cost.fixedSeconds}, {QStringLiteral("seconds_per_timestep"), cost.secondsPerTimestep},
            {QStringLiteral("source"), cost.source}};
}

QString curveCellId(const QString &dataset, const QString &start, const QString &strategy, int seed)
{
    return QStringLiteral("%1/learning-curve/%2/%3/seed%4").arg(dataset, start, strategy).arg(seed);
}

ExperimentSplit curveSplit(const CurveSource &s, int seed)
{
    ExperimentSplit split = makeExperimentSplit(*s.dataset, unsigned(seed));
    for (std::vector<int> *ids : {&split.train, &split.seenEval, &split.unseenEval})
        ids->erase(std::remove_if(ids->begin(), ids->end(), [&](int i) { return !s.labels.known[size_t(i)]; }), ids->end());
    return split;
}

QJsonObject curveManifest(const LearningCurvePlan &plan, const std::vector<CurveSource> &sources)
{
    QJsonArray datasets, starts;
    for (const CurveSource &s : sources) {
        QJsonArray used;
        for (FineTuneStart st : s.starts)
            used.append(fineTuneStartName(st));
        QJsonObject d{{QStringLiteral("name"), s.name},
                      {QStringLiteral("fingerprint"), datasetFingerprint(*s.dataset)},
                      {QStringLiteral("trajectories"), s.dataset->size()},
                      {QStringLiteral("path"), s.dataset->info().path},
                      {QStringLiteral("labels"), s.labels.source},
                      {QStringLiteral("labels_digest"), s.labels.digest},
                      {QStringLiteral("starts"), used}};
        if (!s.note.isEmpty())
            d.insert(QStringLiteral("note"), s.note);
        if (s.singleTask)
            d.insert(QStringLiteral("single_task"), true);
        datasets.append(d);
    }
    for (FineTuneStart st : plan.starts)
        starts.append(fineTuneStartName(st));
    return QJsonObject{{QStringLiteral("kind"), QStringLiteral("learning-curve")},
                       {QStringLiteral("strategies"), QJsonArray::fromStringList(plan.strategies)},
                       {QStringLiteral("starts"), starts},
                       {QStringLiteral("seeds"), plan.seeds},
                       {QStringLiteral("round_fraction"), plan.roundFraction},
                       {QStringLiteral("max_fraction"), plan.maxFraction},
                       {QStringLiteral("warm_start"), plan.warmStart},
                       {QStringLiteral("audit_share"), plan.auditShare},
                       {QStringLiteral("cost"), costJson(plan.cost)},
                       {QStringLiteral("reveal"), plan.revealOutcomes ? QStringLiteral("outcomes") : QStringLiteral("timestamps")},
                       {QStringLiteral("datasets"), datasets},
                       {QStringLiteral("options"), experimentOptionsJson(plan.options)},
                       {QStringLiteral("threads_per_job"), plan.jobs.threadsPerJob}};
}

std::vector<CurveSource> loadSources(const LearningCurvePlan &plan, QStringList &loading)
{
    if (!plan.labelDatabase.isEmpty() && !plan.labelDatabase.contains(QLatin1String("://")) && !QFileInfo::exists(plan.labelDatabase))
        throw DataError(plan.labelDatabase, QString(), QStringLiteral("--labels"), QStringLiteral("no such label database"));
    std::vector<CurveSource> sources;
    for (const QString &path : plan.datasets) {
        CurveSource s;
        s.dataset = openRolloutDataset(path);
        if (plan.labelDatabase.isEmpty() && !plan.revealOutcomes)
            requireGroundTruth(*s.dataset);
        sources.push_back(std::move(s));
    }
    for (CurveSource &s : sources) {
        QElapsedTimer clock;
        clock.start();
        s.name = experimentDatasetName(*s.dataset, FeatureSource::Policy);
        s.data = loadDatasetArrays(*s.dataset, {}, false);
        s.labels = plan.revealOutcomes ? outcomeCurveLabels(*s.dataset, s.data) : applyCurveLabels(*s.dataset, s.data, plan.labelDatabase);
        s.singleTask = makeExperimentSplit(*s.dataset, 0).singleTask;
        for (FineTuneStart wanted : plan.starts) {
            FineTuneStart start = wanted;
            if (wanted == FineTuneStart::Weak && !s.data.hasActionSignals) {
                start = FineTuneStart::TrajectoryLabels;
                s.note = QStringLiteral("no weak-supervision inputs (neither chunks nor the chunk_mse/action_norm "
                                        "signals): the curves start from the trajectory-label detector");
            }
            if (std::find(s.starts.begin(), s.starts.end(), start) == s.starts.end())
                s.starts.push_back(start);
        }
        loading << QStringLiteral("%1: %2 s").arg(s.name).arg(clock.elapsed() / 1000.0, 0, 'f', 1);
    }
    return sources;
}

QJsonObject computeCurve(const CurveSource &s, const ExperimentSplit &split, const Detector &startModel, const CurvePoint &startPoint,
                         const QString &strategy, const std::vector<int> &schedule, const LearningCurvePlan &plan, int seed)
{
    QElapsedTimer clock;
    clock.start();
    QJsonArray points;
    for (const CurvePoint &p : runLearningCurve(s.data, split, startModel, startPoint, strategy, schedule, plan, unsigned(seed)))
        points.append(pointJson(p));
    return {{QStringLiteral("schedule"), intArray(schedule)}, {QStringLiteral("warm_start"), plan.warmStart},
            {QStringLiteral("audit_share"), plan.auditShare}, {QStringLiteral("cost"), costJson(plan.cost)},
            {QStringLiteral("audit_estimator"), kAuditEstimatorVersion},
            {QStringLiteral("pool"), int(split.train.size())}, {QStringLiteral("points"), points},
            {QStringLiteral("labels_digest"), s.labels.digest}, {QStringLiteral("seconds"), clock.elapsed() / 1000.0}};
}

} // namespace

StoredCell readCurveCell(const QString &path, const std::vector<int> &schedule, bool warmStart, const QString &digest, double auditShare)
{
    const StoredCell file = readCellFile(path);
    if (file.state != CellState::Finished)
        return file;
    const QJsonObject &cell = file.cell;
    const QJsonArray stored = cell.value(QStringLiteral("schedule")).toArray();
    if (cell.value(QStringLiteral("points")).toArray().size() != stored.size() + 1 || stored.isEmpty())
        return {CellState::Corrupt, {}, QStringLiteral("its points do not match its schedule")};
    if ((!schedule.empty() && stored != intArray(schedule)) || cell.value(QStringLiteral("warm_start")).toBool() != warmStart ||
        cell.value(QStringLiteral("labels_digest")).toString() != digest)
        return {CellState::Corrupt, {}, QStringLiteral("from another schedule, start or set of labels")};
    if (auditShare >= 0.0 && std::abs(cell.value(QStringLiteral("audit_share")).toDouble(0.0) - auditShare) > 1e-12)
        return {CellState::Corrupt, {}, QStringLiteral("from another audit share")};
    if (auditShare > 0.0 && cell.value(QStringLiteral("audit_estimator")).toInt() != kAuditEstimatorVersion)
        return {CellState::Corrupt, {}, QStringLiteral("from another audit estimator")};
    return file;
}

QStringList learningCurveCellIds(const QJsonObject &manifest)
{
    QStringList ids;
    const int seeds = manifest.value(QStringLiteral("seeds")).toInt();
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray())
        for (const QJsonValue &start : d.toObject().value(QStringLiteral("starts")).toArray())
            for (int seed = 0; seed < seeds; ++seed)
                for (const QJsonValue &strategy : manifest.value(QStringLiteral("strategies")).toArray())
                    ids << curveCellId(d.toObject().value(QStringLiteral("name")).toString(), start.toString(), strategy.toString(), seed);
    return ids;
}

QJsonObject writeLearningCurveResults(const QDir &out, const QJsonObject &manifest, const std::map<QString, QJsonObject> &cells)
{
    QJsonObject byDataset;
    QJsonArray order;
    const int seeds = manifest.value(QStringLiteral("seeds")).toInt();
    for (const QJsonValue &value : manifest.value(QStringLiteral("datasets")).toArray()) {
        const QJsonObject d = value.toObject();
        const QString name = d.value(QStringLiteral("name")).toString();
        order.append(name);
        QJsonObject entry{{QStringLiteral("path"), d.value(QStringLiteral("path"))}, {QStringLiteral("labels"), d.value(QStringLiteral("labels"))}};
        if (d.contains(QStringLiteral("note")))
            entry.insert(QStringLiteral("note"), d.value(QStringLiteral("note")));
        if (d.value(QStringLiteral("single_task")).toBool())
            entry.insert(QStringLiteral("single_task"), true);
        QJsonObject byStart;
        for (const QJsonValue &start : d.value(QStringLiteral("starts")).toArray()) {
            QJsonObject curves;
            for (const QJsonValue &strategy : manifest.value(QStringLiteral("strategies")).toArray()) {
                QJsonObject bySeed;
                for (int seed = 0; seed < seeds; ++seed)
                    bySeed.insert(QString::number(seed), cells.at(curveCellId(name, start.toString(), strategy.toString(), seed)));
                curves.insert(strategy.toString(), bySeed);
            }
            byStart.insert(start.toString(), QJsonObject{{QStringLiteral("curves"), curves}});
        }
        entry.insert(QStringLiteral("starts"), byStart);
        byDataset.insert(name, entry);
    }
    QJsonObject results{{QStringLiteral("datasets"), byDataset}, {QStringLiteral("dataset_order"), order},
                        {QStringLiteral("seeds"), seeds}, {QStringLiteral("round_fraction"), manifest.value(QStringLiteral("round_fraction"))},
                        {QStringLiteral("max_fraction"), manifest.value(QStringLiteral("max_fraction"))},
                        {QStringLiteral("warm_start"), manifest.value(QStringLiteral("warm_start"))},
                        {QStringLiteral("audit_share"), manifest.value(QStringLiteral("audit_share"))},
                        {QStringLiteral("cost"), manifest.value(QStringLiteral("cost"))},
                        {QStringLiteral("reveal"), manifest.value(QStringLiteral("reveal"))},
                        {QStringLiteral("default_strategy"), strategyName(defaultStrategy())}};
    summariseLearningCurves(results);
    writeJsonFile(out.filePath(QStringLiteral("learning-curves.json")), results);
    QSaveFile md(out.filePath(QStringLiteral("learning-curves.md")));
    if (!md.open(QIODevice::WriteOnly | QIODevice::Text))
        throw DataError(md.fileName(), QString(), QString(), QStringLiteral("cannot write: %1").arg(md.errorString()));
    md.write(learningCurveMarkdown(results).toUtf8());
    if (!md.commit())
        throw DataError(md.fileName(), QString(), QString(), QStringLiteral("cannot write: %1").arg(md.errorString()));
    return results;
}

ExperimentRun runLearningCurves(const LearningCurvePlan &plan, const ProgressCallback &progress)
{
    validate(plan);
    ExperimentRun run;
    std::vector<CurveSource> sources = loadSources(plan, run.loading);
    QDir out(QFileInfo(plan.outputDir).absoluteFilePath());
    if (!out.mkpath(QStringLiteral(".")))
        throw DataError(plan.outputDir, QString(), QString(), QStringLiteral("cannot create the output folder"));
    const QJsonObject manifest = curveManifest(plan, sources);
    claimExperimentFolder(out.path(), manifest);

    std::map<QString, QJsonObject> cells;
    std::vector<CurveGroup> groups;
    for (size_t k = 0; k < sources.size(); ++k)
        for (FineTuneStart start : sources[k].starts)
            for (int seed = 0; seed < plan.seeds; ++seed) {
                const std::vector<int> schedule =
                    labelSchedule(int(curveSplit(sources[k], seed).train.size()), plan.roundFraction, plan.maxFraction);
                CurveGroup group{k, start, seed, {}};
                for (const QString &strategy : plan.strategies) {
                    const QString id = curveCellId(sources[k].name, fineTuneStartName(start), strategy, seed);
                    const StoredCell found = readCurveCell(out.filePath(QStringLiteral("cells/%1.json").arg(id)), schedule, plan.warmStart,
                                                           sources[k].labels.digest, plan.auditShare);
                    if (found.state == CellState::Corrupt)
                        run.corrupt << QStringLiteral("%1: %2").arg(out.filePath(QStringLiteral("cells/%1.json").arg(id)), found.problem);
                    if (found.state == CellState::Finished) {
                        cells[id] = found.cell;
                        ++run.kept;
                    } else if (plan.shard.owns(id)) {
                        group.strategies.push_back(strategy);
                    } else {
                        ++run.otherShards;
                    }
                }
                if (!group.strategies.empty())
                    groups.push_back(std::move(group));
            }

    // The largest datasets' groups first, as runExperiments orders its cells; then one job per
    // curve, so the curves of one group spread over the workers. A group's start model is
    // trained once, by the first of its curves to need it.
    std::vector<long long> rows;
    for (const CurveSource &source : sources)
        rows.push_back(datasetRows(*source.dataset));
    std::stable_sort(groups.begin(), groups.end(), [&](const CurveGroup &a, const CurveGroup &b) { return rows[a.source] > rows[b.source]; });
    std::vector<std::pair<size_t, size_t>> curves; // (group, strategy)
    for (size_t g = 0; g < groups.size(); ++g)
        for (size_t k = 0; k < groups[g].strategies.size(); ++k)
            curves.emplace_back(g, k);
    struct StartModel
    {
        Detector detector;
        CurvePoint point;
    };
    LoadOnce<StartModel> startModels(groups.size());

    CellProgress cellProgress(progress, run.kept, run.kept + (long long)curves.size());
    if (run.kept > 0)
        cellProgress.report(QStringLiteral("%1 finished curves kept").arg(run.kept), false);
    std::mutex cellsMutex;
    runParallel(plan.jobs, int(curves.size()), [&](int k) {
        const CurveGroup &g = groups[curves[size_t(k)].first];
        const QString &strategy = g.strategies[curves[size_t(k)].second];
        const CurveSource &s = sources[g.source];
        const QString startName = fineTuneStartName(g.start);
        const QString label = QStringLiteral("%1 %2 %3 seed %4").arg(s.name, startName, strategy).arg(g.seed);
        ExperimentOptions options = plan.options;
        options.seed = unsigned(g.seed);
        if (!cellProgress.report(label, false) || (options.cancel && options.cancel->load()))
            throw Cancelled{};
        const ExperimentSplit split = curveSplit(s, g.seed);
        const std::vector<int> schedule = labelSchedule(int(split.train.size()), plan.roundFraction, plan.maxFraction);
        const StartModel &start = startModels.get(curves[size_t(k)].first, [&] {
            Detector detector = startingDetector(g.start, DetectorKind::Mlp, s.data, split, options);
            const CurvePoint point = evaluateCurvePoint(s.data, split, detector, 0);
            return StartModel{std::move(detector), point};
        });
        const QJsonObject cell = computeCurve(s, split, start.detector, start.point, strategy, schedule, plan, g.seed);
        const QString id = curveCellId(s.name, startName, strategy, g.seed);
        const QString path = out.filePath(QStringLiteral("cells/%1.json").arg(id));
        QDir().mkpath(QFileInfo(path).absolutePath());
        writeJsonFile(path, cell);
        {
            std::lock_guard lock(cellsMutex);
            cells[id] = cell;
        }
        cellProgress.report(label + QStringLiteral(" done"), true);
    });
    for (const CurveGroup &g : groups)
        run.computed += int(g.strategies.size());
    if (run.otherShards > 0)
        return run;
    reportProgress(progress, 1, 1, QStringLiteral("done"));
    run.results = writeLearningCurveResults(out, manifest, cells);
    return run;
}

} // namespace failurespot
