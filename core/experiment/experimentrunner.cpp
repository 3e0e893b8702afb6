#include "experimentrunner.h"

#include "experiment/jsonfiles.h"
#include "experiment/experimentevaluation.h"
#include "experiment/experimenttables.h"
#include "eval/metrics.h"

#include "conformal/functionalband.h"
#include "data/dataerror.h"
#include "data/rolloutcollection.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QTextStream>

#include <cmath>

namespace failurespot {

namespace {

const std::vector<double> kPretrainFractions = {0.2, 0.4, 0.6, 0.8};
const std::vector<double> kBudgets = {0.0, 0.05, 0.1, 0.15, 0.2};

QString slug(const QString &method)
{
    QString s = method.toLower();
    for (QChar &c : s)
        if (!c.isLetterOrNumber() && c != u'.' && c != u'=')
            c = u'-';
    return s;
}

bool parseScaling(const QString &method, double &pretrain, double &budget)
{
    // "FailureSpot-MLP p=0.2 b=0.05"
    const QStringList parts = method.split(u' ');
    if (parts.size() != 3 || !parts[1].startsWith(QLatin1String("p=")) || !parts[2].startsWith(QLatin1String("b=")))
        return false;
    pretrain = parts[1].mid(2).toDouble();
    budget = parts[2].mid(2).toDouble();
    return true;
}

QJsonObject evaluateCell(const ExperimentData &data, const ExperimentSplit &split, const MethodOutput &out, double seconds)
{
    QJsonObject cell{{QStringLiteral("applicable"), out.applicable}, {QStringLiteral("note"), out.note},
                     {QStringLiteral("seconds"), seconds}, {QStringLiteral("annotated"), int(out.annotated.size())}};
    if (!out.applicable)
        return cell;
    // The band: held-out seen-task successes, SAFE's linear quantile (as the paper reports).
    const std::vector<ConformalBand> bands = seenSuccessBands(data, split, out.scores, standardAlphas());
    for (const auto &[name, ids] : {std::pair{QStringLiteral("seen"), split.seenEval}, std::pair{QStringLiteral("unseen"), split.unseenEval}}) {
        try {
            QJsonObject m = metricsToJson(evaluateDetection(evaluatedTrajectories(data, ids, out.scores), data.taskMinSteps, bands));
            if (!data.hasTimestampLabels) {
                // Without timestamp labels only trajectory-level numbers mean anything.
                m.remove(QStringLiteral("timestamp_auroc"));
                m.remove(QStringLiteral("timestamp_auroc_before_task_min_step"));
                m.remove(QStringLiteral("alphas"));
            }
            cell.insert(name, m);
        } catch (const std::invalid_argument &e) {
            cell.insert(name, QJsonObject{{QStringLiteral("error"), QString::fromUtf8(e.what())}});
        }
    }
    if (!bands.empty()) {
        QJsonArray band;
        const ConformalBand &b = bands[2]; // alpha = 0.1, for the example figure
        for (Eigen::Index t = 0; t < b.band.size(); ++t)
            band.append(jsonNumber(b.band[t]));
        cell.insert(QStringLiteral("band_alpha_0.1"), band);
    }
    return cell;
}

void writeScores(const QString &path, const ExperimentData &data, const ExperimentSplit &split, const MethodOutput &out)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write: %1").arg(f.errorString()));
    QTextStream s(&f);
    s.setRealNumberPrecision(7);
    // score: what the metrics and the band use; p: the method's p_t where it has one (SAFE-MLP's
    // score is the cumulative sum of it), empty otherwise.
    s << "trajectory,split,task,success,t,score,p,y\n";
    for (const auto &[name, ids] : {std::pair{QStringLiteral("seen"), split.seenEval}, std::pair{QStringLiteral("unseen"), split.unseenEval}})
        for (int i : ids) {
            const Eigen::VectorXf &score = out.scores.at(i);
            const auto probability = out.probabilities.find(i);
            for (Eigen::Index t = 0; t < score.size(); ++t) {
                const QString y = data.hasTimestampLabels ? QString::number(data.groundTruth[data.features.offsets[size_t(i)] + t]) : QString();
                s << data.dataset->trajectory(i).key << ',' << name << ',' << data.task[size_t(i)] << ',' << int(!data.failed[size_t(i)])
                  << ',' << t << ',' << score[t] << ',';
                if (probability != out.probabilities.end())
                    s << probability->second[t];
                s << ',' << y << '\n';
            }
        }
    s.flush();
    if (!f.commit())
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write: %1").arg(f.errorString()));
}

struct Progress
{
    const ProgressCallback &callback;
    long long &done;
    long long total;
};

// Every seed and method of one dataset read with one choice of features: finished cells are
// read back, missing ones computed and stored. Returns method -> seed -> cell.
QJsonObject runDatasetCells(const RolloutDataset &dataset, ExperimentFeatures features, const QString &name,
                            const QStringList &methods, const ExperimentPlan &plan, const QDir &out, Progress p)
{
    std::unique_ptr<ExperimentData> data; // loaded only when a cell must be computed
    QJsonObject cells;
    for (int seed = 0; seed < plan.seeds; ++seed) {
        const ExperimentSplit split = makeExperimentSplit(dataset, unsigned(seed));
        for (const QString &method : methods) {
            if (!reportProgress(p.callback, p.done, p.total, QStringLiteral("%1 %2 seed %3").arg(name, method).arg(seed)))
                throw Cancelled{};
            ++p.done;
            const QString cellPath = out.filePath(QStringLiteral("cells/%1/%2/seed%3.json").arg(name, slug(method)).arg(seed));
            QJsonObject cell;
            if (QFile::exists(cellPath)) {
                QFile f(cellPath);
                if (f.open(QIODevice::ReadOnly))
                    cell = QJsonDocument::fromJson(f.readAll()).object();
            }
            if (cell.isEmpty()) {
                if (!data)
                    data = std::make_unique<ExperimentData>(loadExperimentData(dataset, {}, true, features));
                ExperimentOptions options = plan.options;
                options.seed = unsigned(seed);
                QString base = method;
                double pretrain = 1.0, budget = options.budgetFraction;
                // Data scaling, as the paper: the fraction of each seen task's rollouts in
                // the (pretraining) training split varies, the rest is held out; the main
                // configuration is 60 %.
                ExperimentSplit cellSplit = split;
                if (parseScaling(method, pretrain, budget)) {
                    base = QStringLiteral("FailureSpot-MLP");
                    options.budgetFraction = budget;
                    cellSplit = makeExperimentSplit(dataset, unsigned(seed), kSeenTaskFraction, pretrain);
                }
                QElapsedTimer clock;
                clock.start();
                const MethodOutput output = runMethod(base, *data, cellSplit, options);
                if (options.cancel && options.cancel->load())
                    throw Cancelled{};
                cell = evaluateCell(*data, cellSplit, output, clock.elapsed() / 1000.0);
                if (output.applicable) {
                    out.mkpath(QStringLiteral("scores/%1/%2").arg(name, slug(method)));
                    writeScores(out.filePath(QStringLiteral("scores/%1/%2/seed%3.csv").arg(name, slug(method)).arg(seed)), *data, cellSplit, output);
                }
                QDir().mkpath(QFileInfo(cellPath).absolutePath());
                writeJsonFile(cellPath, cell);
            }
            QJsonObject byMethod = cells.value(method).toObject();
            byMethod.insert(QString::number(seed), cell);
            cells.insert(method, byMethod);
        }
    }
    return cells;
}

} // namespace

QString datasetShortName(const RolloutDataset &dataset)
{
    const QString policy = dataset.info().policy;
    const QString path = QDir::cleanPath(dataset.info().path);
    QString name = QFileInfo(path).completeBaseName();
    if (dataset.info().format == QLatin1String("pi0-libero-jsonl")) {
        name = QStringLiteral("pi0-real");
    } else if (const auto *collection = dynamic_cast<const RolloutCollection *>(&dataset)) {
        // A folder by its name (which may hold dots); a list by its files' base names, in the
        // collection's order, short enough for a folder name under cells/.
        QStringList names;
        for (int m = 0; m < collection->memberCount(); ++m)
            names << QFileInfo(collection->member(m).info().path).completeBaseName();
        name = QFileInfo(path).isDir() ? QFileInfo(path).fileName() : names.join(u'+');
        if (name.size() > 60)
            name = QStringLiteral("%1+%2 more").arg(names.first()).arg(names.size() - 1);
    }
    return name.isEmpty() ? policy : name;
}

QString experimentDatasetName(const RolloutDataset &dataset, ExperimentFeatures features)
{
    const QString name = datasetShortName(dataset);
    return features == ExperimentFeatures::Signals ? name + QStringLiteral(" (signals)") : name;
}

QStringList methodsForTable(const QString &table)
{
    QStringList methods;
    if (table == QLatin1String("overall") || table == QLatin1String("all"))
        methods += overallMethods();
    if (table == QLatin1String("ablation") || table == QLatin1String("all"))
        for (const QString &m : ablationMethods())
            if (!methods.contains(m))
                methods << m;
    if (table == QLatin1String("scaling") || table == QLatin1String("all"))
        for (double p : kPretrainFractions)
            for (double b : kBudgets)
                methods << QStringLiteral("FailureSpot-MLP p=%1 b=%2").arg(p).arg(b);
    return methods;
}

QJsonObject runExperiments(const ExperimentPlan &plan, const ProgressCallback &progress)
{
    QStringList methods = methodsForTable(plan.table);
    if (methods.isEmpty())
        throw DataError(plan.outputDir, QString(), QStringLiteral("--table"),
                        QStringLiteral("'%1' is not one of overall, ablation, scaling, all").arg(plan.table));
    if (!plan.methods.isEmpty()) {
        for (const QString &m : plan.methods)
            if (!methods.contains(m))
                throw DataError(plan.outputDir, QString(), QStringLiteral("--methods"),
                                QStringLiteral("'%1' is not a method of the %2 table (%3)").arg(m, plan.table, methods.join(QStringLiteral(", "))));
        methods = plan.methods;
    }
    QDir out(QFileInfo(plan.outputDir).absoluteFilePath());
    if (!out.mkpath(QStringLiteral(".")))
        throw DataError(plan.outputDir, QString(), QString(), QStringLiteral("cannot create the output folder"));
    const long long total = (long long)(plan.datasets.size()) * (long long)(plan.features.size()) * plan.seeds * methods.size();
    long long done = 0;
    QJsonObject cellsByDataset;
    QJsonArray order; // the datasets in the order given, for the tables (JSON objects sort keys)
    for (const QString &path : plan.datasets) {
        auto dataset = openRolloutDataset(path);
        for (const ExperimentFeatures features : plan.features) {
            const QString name = experimentDatasetName(*dataset, features);
            order.append(name);
            cellsByDataset.insert(name, runDatasetCells(*dataset, features, name, methods, plan, out,
                                                        Progress{progress, done, total}));
        }
    }
    reportProgress(progress, total, total, QStringLiteral("done"));
    QJsonObject results = aggregateResults(cellsByDataset, plan.seeds);
    results.insert(QStringLiteral("dataset_order"), order);
    writeJsonFile(out.filePath(QStringLiteral("results.json")), results);
    QSaveFile tables(out.filePath(QStringLiteral("tables.md")));
    if (tables.open(QIODevice::WriteOnly | QIODevice::Text)) {
        tables.write(renderTables(results, plan.table).toUtf8());
        tables.commit();
    }
    return results;
}

} // namespace failurespot
