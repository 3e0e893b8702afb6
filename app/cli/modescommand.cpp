#include "command.h"
#include "commandoptions.h"

#include "cliprogress.h"
#include "figures.h"
#include "data/dataerror.h"
#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "experiment/modeanalysis.h"
#include "model/detector.h"
#include "store/countinglabel.h"
#include "store/labelstore.h"
#include "store/storebackend.h"
#include "store/storeerror.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

#include <atomic>
#include <cmath>
#include <memory>

namespace failurespot::cli {

namespace {

const QString kModesCommand = QStringLiteral("modes");
constexpr int kStripFrames = 6;

// Per trajectory of the dataset: its counting label (store/countinglabel.h, the project's one rule).
std::map<QString, Annotation> finishedLabels(LabelStore &store, const QString &fingerprint)
{
    return countingLabels(store.annotations(fingerprint));
}

void writeText(const QString &path, const QByteArray &bytes)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) < 0 || !f.commit())
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write: %1").arg(f.errorString()));
}

QStringList modeUnion(const std::vector<ModeAnalysis> &analyses)
{
    QStringList modes;
    for (const QString &m : failureModeNames())
        for (const ModeAnalysis &a : analyses)
            for (const ModeCount &c : a.counts)
                if (c.mode == m && !modes.contains(m))
                    modes << m;
    for (const ModeAnalysis &a : analyses)
        for (const ModeCount &c : a.counts)
            if (!modes.contains(c.mode))
                modes << c.mode;
    return modes;
}

double share(const ModeAnalysis &a, const QString &mode)
{
    for (const ModeCount &c : a.counts)
        if (c.mode == mode && a.deviating > 0)
            return double(c.count) / double(a.deviating);
    return 0.0;
}

// cv::Mat to QImage here, at the UI boundary; .copy() so the image owns its pixels.
ModeFrameStrip frameStrip(const RolloutDataset &dataset, const ModeAnalysis &a, const QString &mode)
{
    ModeFrameStrip strip;
    for (const ModeRepresentative &r : a.representatives) {
        if (r.mode != mode || r.frameCount <= 0)
            continue;
        const int first = r.onsetFrame >= 0 ? std::min(r.onsetFrame, r.frameCount - 1) : r.frameCount / 2;
        strip.caption = QStringLiteral("%1: %2 %3, frames from t_dev = %4").arg(mode, a.dataset, r.key).arg(r.onset);
        for (int k = 0; k < kStripFrames; ++k) {
            const int index = first + int(std::lround(double(k) * (r.frameCount - 1 - first) / (kStripFrames - 1)));
            const cv::Mat m = dataset.frame(r.trajectory, index);
            if (m.empty() || m.type() != CV_8UC3)
                continue;
            strip.frames.push_back(QImage(m.data, m.cols, m.rows, int(m.step), QImage::Format_RGB888).copy());
        }
    }
    return strip;
}

// FailureSpot-MLP when every dataset has it, else the method applicable on the most datasets
// (the others then show "n/a").
QString delayMethod(const std::vector<ModeAnalysis> &analyses)
{
    QStringList candidates{QStringLiteral("FailureSpot-MLP")};
    for (const ModeAnalysis &a : analyses)
        for (const MethodModeResult &m : a.methods)
            if (!candidates.contains(m.method))
                candidates << m.method;
    QString best;
    long bestCount = 0;
    for (const QString &c : candidates) {
        const long n = std::count_if(analyses.begin(), analyses.end(), [&](const ModeAnalysis &a) {
            return std::any_of(a.methods.begin(), a.methods.end(), [&](const MethodModeResult &m) { return m.method == c && m.applicable; });
        });
        if (n > bestCount) {
            best = c;
            bestCount = n;
        }
    }
    return best;
}

QStringList renderFigures(const std::vector<ModeAnalysis> &analyses, const std::vector<std::unique_ptr<RolloutDataset>> &datasets,
                          const QDir &dir, QString *error)
{
    QStringList written, problems;
    const QStringList modes = modeUnion(analyses);
    if (modes.isEmpty()) {
        *error = QStringLiteral("no deviating trajectories, no figures");
        return written;
    }
    ModeBreakdown b;
    b.title = QStringLiteral("Failure modes per policy");
    b.modes = modes;
    for (const ModeAnalysis &a : analyses) {
        ModeShares s{a.dataset, {}};
        for (const QString &m : modes)
            s.shares.push_back(share(a, m));
        b.policies.push_back(s);
    }
    // Each mode's strip comes from the policy where that mode is most common.
    for (const QString &m : modes) {
        size_t best = 0;
        for (size_t i = 1; i < analyses.size(); ++i)
            if (share(analyses[i], m) > share(analyses[best], m))
                best = i;
        b.strips.push_back(frameStrip(*datasets[best], analyses[best], m));
    }
    QString e;
    const QString breakdown = dir.filePath(QStringLiteral("modes-breakdown.png"));
    if (renderModeBreakdownFigure(b, breakdown, &e))
        written << breakdown;
    else
        problems << e;
    const QString method = delayMethod(analyses);
    GroupedBars g;
    g.title = QStringLiteral("Median normalised delay per mode: %1 by policy (alpha %2)").arg(method).arg(analyses.front().alpha);
    g.valueAxis = QStringLiteral("median (tau - t_dev) / T");
    g.groups = modes;
    for (const ModeAnalysis &a : analyses) {
        g.series << a.dataset;
        std::vector<double> row;
        for (const QString &m : modes) {
            double v = std::nan("");
            for (const MethodModeResult &r : a.methods)
                if (r.method == method)
                    for (const ModeMetrics &mm : r.modes)
                        if (mm.mode == m)
                            v = mm.medianDelayNormalised;
            row.push_back(v);
        }
        g.values.push_back(row);
    }
    const QString delay = dir.filePath(QStringLiteral("modes-delay.png"));
    if (method.isEmpty())
        problems << QStringLiteral("no method is applicable on any dataset, no delay figure");
    else if (renderModeDelayFigure(g, delay, &e))
        written << delay;
    else
        problems << e;
    *error = problems.join(QStringLiteral("; "));
    return written;
}

} // namespace

int runModes(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Failure modes per policy (labels, else ground truth, else discovered from the actions) and how each "
        "detector does per mode: detection rate, median delay and AUROC at a band calibrated on seen-task "
        "successes. Writes DIR/modes.json, DIR/modes.md, DIR/modes-breakdown.png and DIR/modes-delay.png."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout files, one per policy"), QStringLiteral("FILE..."));
    const QCommandLineOption model(QStringLiteral("model"), QStringLiteral("also score this trained detector"), QStringLiteral("M.fsdet"));
    const QCommandLineOption labels(QStringLiteral("labels"), QStringLiteral("label database whose finished labels win over ground truth"),
                                    QStringLiteral("DB"));
    const QCommandLineOption methods(QStringLiteral("methods"), QStringLiteral("comma-separated methods, or all (default all unless --model)"),
                                     QStringLiteral("NAMES"));
    const QCommandLineOption alpha(QStringLiteral("alpha"), QStringLiteral("band significance level (default 0.1)"), QStringLiteral("A"),
                                   QStringLiteral("0.1"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("split, discovery and training seed (default 0)"), QStringLiteral("N"),
                                  QStringLiteral("0"));
    const QCommandLineOption epochs(QStringLiteral("epochs"), QStringLiteral("scale every method's epochs by this factor (default 1)"),
                                    QStringLiteral("X"), QStringLiteral("1"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("output folder"), QStringLiteral("DIR"));
    parser.addOptions({model, labels, methods, alpha, seed, epochs, output});
    parser.process(arguments);
    const QStringList files = parser.positionalArguments();
    bool okAlpha = false, okSeed = false, okEpochs = false;
    ModeAnalysisOptions options;
    options.alpha = parser.value(alpha).toDouble(&okAlpha);
    options.seed = parser.value(seed).toUInt(&okSeed);
    const double scale = parser.value(epochs).toDouble(&okEpochs);
    if (files.isEmpty() || !parser.isSet(output) || !okAlpha || options.alpha <= 0 || options.alpha >= 1 || !okSeed || !okEpochs || scale <= 0)
        return usage(parser);
    for (const QString &f : files)
        if (!QFileInfo::exists(f))
            return fail(kModesCommand, QStringLiteral("%1: no such file").arg(f));
    if (parser.isSet(methods) && parser.value(methods) != QLatin1String("all")) {
        for (const QString &m : parser.value(methods).split(u',', Qt::SkipEmptyParts)) {
            if (!overallMethods().contains(m.trimmed()) && !ablationMethods().contains(m.trimmed()))
                return fail(kModesCommand, QStringLiteral("unknown method '%1' (known: %2)").arg(m, overallMethods().join(QStringLiteral(", "))));
            options.methods << m.trimmed();
        }
    } else if (parser.isSet(methods) || !parser.isSet(model)) {
        options.methods = overallMethods();
    }
    scaleEpochs(options.experiment, scale);
    std::atomic<bool> &cancel = cancelFlag();
    options.experiment.cancel = &cancel;
    try {
        if (parser.isSet(model)) {
            options.modelPath = parser.value(model);
            (void)Detector::load(options.modelPath); // a bad model fails now, not after an hour of training
        }
        std::unique_ptr<LabelStore> store;
        if (parser.isSet(labels)) {
            const QString db = parser.value(labels);
            if (!databaseExists(db))
                return fail(kModesCommand, QStringLiteral("%1: no such label database").arg(db));
            store = std::make_unique<LabelStore>(db);
        }
        CliProgress progress(kModesCommand);
        auto report = progress.callback();
        const ProgressCallback callback = [&](long long done, long long total, const QString &label) {
            const bool go = report(done, total, label);
            if (!go)
                cancel.store(true); // also stops a training in progress between batches
            return go;
        };
        std::vector<std::unique_ptr<RolloutDataset>> datasets;
        std::vector<ModeAnalysis> analyses;
        for (const QString &f : files) {
            datasets.push_back(openRolloutDataset(f));
            const RolloutDataset &d = *datasets.back();
            options.labels.clear();
            if (store) {
                options.labels = finishedLabels(*store, datasetFingerprint(d));
                if (options.labels.empty())
                    err() << "failurespot-cli modes: " << store->path() << " has no finished labels for " << f
                          << "; using its ground truth" << Qt::endl;
            }
            analyses.push_back(analyseModes(d, options, callback));
            if (store) {
                const FailureTaxonomy taxonomy = store->taxonomy();
                for (const ModeDefinition &m : taxonomy.modes())
                    analyses.back().modeNames[m.id] = m.name;
            }
        }
        progress.finish();
        QDir dir(QFileInfo(parser.value(output)).absoluteFilePath());
        if (!dir.mkpath(QStringLiteral(".")))
            return fail(kModesCommand, QStringLiteral("%1: cannot create the output folder").arg(dir.path()));
        writeText(dir.filePath(QStringLiteral("modes.json")), QJsonDocument(modeAnalysesToJson(analyses)).toJson(QJsonDocument::Indented));
        writeText(dir.filePath(QStringLiteral("modes.md")), renderModeMarkdown(analyses).toUtf8());
        out() << "wrote " << dir.filePath(QStringLiteral("modes.json")) << " and modes.md" << Qt::endl;
        QString error;
        for (const QString &f : renderFigures(analyses, datasets, dir, &error))
            out() << "figure " << f << "\n";
        out().flush();
        if (!error.isEmpty())
            return fail(kModesCommand, QStringLiteral("figures: %1").arg(error));
        return Ok;
    } catch (const DataError &e) {
        return fail(kModesCommand, e.text());
    } catch (const StoreError &e) {
        return fail(kModesCommand, e.text());
    } catch (const Cancelled &) {
        return fail(kModesCommand, QStringLiteral("cancelled; nothing was written"));
    }
}

} // namespace failurespot::cli
