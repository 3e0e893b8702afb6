#include "modeanalysis.h"
#include "data/notanumber.h"

#include "experiment/experimentrunner.h"
#include "eval/metrics.h"
#include "modes/modediscovery.h"

#include "conformal/functionalband.h"
#include "data/dataerror.h"
#include "data/rolloutdataset.h"
#include "model/detector.h"
#include "model/trainingdata.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace failurespot {

namespace {


bool isNoMode(const QString &mode)
{
    return mode.isEmpty() || mode == QLatin1String("none");
}

// The known modes first, in the order the label tools show them, then anything else by name.
std::vector<QString> orderedModes(const std::map<QString, int> &present)
{
    std::vector<QString> order;
    for (const QString &m : failureModeNames())
        if (present.count(m))
            order.push_back(m);
    for (const auto &[m, n] : present)
        if (std::find(order.begin(), order.end(), m) == order.end())
            order.push_back(m);
    return order;
}

// Prefers a failure with a known onset and frames, so the strip shows the mode as it unfolds;
// among those the first by dataset index (simple and reproducible rather than "most typical").
ModeRepresentative pickRepresentative(const RolloutDataset &dataset, const std::vector<TrajectoryMode> &modes,
                                      const QString &mode)
{
    ModeRepresentative r;
    r.mode = mode;
    int bestRank = -1;
    for (int i = 0; i < dataset.size(); ++i) {
        const TrajectoryMode &m = modes[size_t(i)];
        if (!m.deviating || m.mode != mode)
            continue;
        const TrajectoryInfo &t = dataset.trajectory(i);
        const int rank = 4 * (t.frameSource != FrameSource::None) + 2 * (m.onset >= 0) + int(m.failed);
        if (rank > bestRank) {
            bestRank = rank;
            r.trajectory = i;
        }
    }
    if (r.trajectory < 0)
        return r;
    const TrajectoryInfo &t = dataset.trajectory(r.trajectory);
    r.key = t.key;
    r.onset = modes[size_t(r.trajectory)].onset;
    r.frameCount = t.frameSource == FrameSource::None ? 0 : dataset.frameCount(r.trajectory);
    if (r.onset >= 0) {
        const TrajectoryData d = dataset.loadTrajectory(r.trajectory);
        if (size_t(r.onset) < d.envStep.size())
            r.onsetFrame = d.envStep[size_t(r.onset)];
    }
    return r;
}

// The scores of a detector file for every evaluated trajectory.
MethodOutput scoreModel(const QString &path, const DatasetArrays &data, const ExperimentSplit &split)
{
    const Detector detector = Detector::load(path);
    if (detector.config.inputDim != data.features.rows.cols())
        throw DataError(path, QString(), QStringLiteral("input"),
                        QStringLiteral("the model expects %1 features per timestamp, %2 has %3")
                            .arg(detector.config.inputDim)
                            .arg(data.dataset->info().path)
                            .arg(data.features.rows.cols()));
    MethodOutput out;
    out.note = QStringLiteral("detector file, scored on every evaluation trajectory");
    for (const auto *ids : {&split.seenEval, &split.unseenEval})
        for (int i : *ids)
            out.scores[i] = detector.score(data.features.trajectory(i));
    return out;
}

MethodModeResult evaluateMethod(const QString &name, const MethodOutput &out, const DatasetArrays &data,
                                const ExperimentSplit &split, const ModeAnalysis &a)
{
    MethodModeResult r;
    r.method = name;
    r.applicable = out.applicable;
    r.note = out.note;
    if (!out.applicable)
        return r;
    std::vector<Eigen::VectorXf> calibration;
    int longest = 0;
    for (const auto &[i, p] : out.scores)
        longest = std::max(longest, int(p.size()));
    for (int i : split.seenEval)
        if (!a.perTrajectory[size_t(i)].failed)
            calibration.push_back(out.scores.at(i));
    ConformalBand band;
    try {
        band = calibrateBand(calibration, a.alpha, BandQuantile::Linear, 0, longest);
    } catch (const std::invalid_argument &e) {
        r.applicable = false;
        r.note = QStringLiteral("no band: %1").arg(QString::fromUtf8(e.what()));
        return r;
    }
    std::vector<EvaluatedTrajectory> evaluated;
    std::vector<QString> modes;
    for (const auto *ids : {&split.seenEval, &split.unseenEval})
        for (int i : *ids) {
            const TrajectoryMode &m = a.perTrajectory[size_t(i)];
            EvaluatedTrajectory t;
            t.key = data.dataset->trajectory(i).key;
            t.task = data.task[size_t(i)];
            t.failed = m.failed;
            t.tDev = m.onset;
            t.scores = out.scores.at(i);
            // The resolved labels, not only the file's: a human onset moves the delay too.
            t.labels = m.onset >= 0 ? timestepLabels(data.rows(i), m.failed, m.onset, m.recovery)
                                    : Eigen::VectorXf::Constant(data.rows(i), float(m.failed));
            evaluated.push_back(std::move(t));
            modes.push_back(m.deviating ? m.mode : QStringLiteral("none"));
        }
    const std::vector<ModeMetrics> found = perModeMetrics(evaluated, modes, band);
    // One row per mode of the dataset, so tables line up across methods even when the
    // evaluation split holds no trajectory of a rare mode.
    for (const ModeCount &c : a.counts) {
        auto it = std::find_if(found.begin(), found.end(), [&](const ModeMetrics &m) { return m.mode == c.mode; });
        if (it != found.end()) {
            r.modes.push_back(*it);
            continue;
        }
        ModeMetrics empty;
        empty.mode = c.mode;
        empty.detectionRate = empty.medianDelay = empty.medianDelayNormalised = empty.timestampAuroc = kNaN;
        r.modes.push_back(empty);
    }
    return r;
}

} // namespace

QString modeSourceName(ModeSource source)
{
    switch (source) {
    case ModeSource::Label: return QStringLiteral("label");
    case ModeSource::GroundTruth: return QStringLiteral("ground truth");
    case ModeSource::Outcome: return QStringLiteral("outcome");
    case ModeSource::Discovery: return QStringLiteral("discovery");
    }
    return QString();
}

TrajectoryMode resolveTrajectoryMode(const TrajectoryInfo &info, const Annotation *label)
{
    TrajectoryMode m;
    if (label && label->outcome) {
        m.source = m.modeSource = ModeSource::Label;
        m.deviating = *label->outcome != Outcome::CleanSuccess;
        m.failed = *label->outcome == Outcome::Failure;
        if (m.deviating) {
            m.onset = label->tDev;
            m.recovery = m.failed ? -1 : label->tRec;
            m.mode = isNoMode(label->failureMode) ? QString() : label->failureMode;
        }
        return m;
    }
    m.failed = info.hasSuccess && !info.success;
    if (info.hasGroundTruth) {
        m.source = m.modeSource = ModeSource::GroundTruth;
        m.deviating = m.failed || info.gtTDev >= 0;
        m.onset = info.gtTDev;
        m.recovery = info.gtTRec;
        if (m.deviating && !isNoMode(info.gtMode))
            m.mode = info.gtMode;
        return m;
    }
    m.source = m.modeSource = ModeSource::Outcome;
    m.deviating = m.failed;
    return m;
}

ModeAnalysis analyseModes(const RolloutDataset &dataset, const ModeAnalysisOptions &options,
                          const ProgressCallback &progress)
{
    QStringList methods = options.methods;
    if (methods.isEmpty() && options.modelPath.isEmpty())
        methods = overallMethods();
    const long long total = 2 + methods.size() + (options.modelPath.isEmpty() ? 0 : 1);
    long long done = 0;
    ModeAnalysis a;
    a.dataset = datasetShortName(dataset);
    a.policy = dataset.info().policy;
    a.path = dataset.info().path;
    a.trajectories = dataset.size();
    a.alpha = options.alpha;
    auto step = [&](const QString &label) {
        if (!reportProgress(progress, done++, total, QStringLiteral("%1: %2").arg(a.dataset, label)))
            throw Cancelled{};
    };
    step(QStringLiteral("loading"));
    const DatasetArrays data = loadDatasetArrays(dataset);

    step(QStringLiteral("discovering modes"));
    ModeDiscoveryInput in;
    in.seed = options.seed;
    in.signals = &data.signals;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        auto label = options.labels.find(t.key);
        a.perTrajectory.push_back(resolveTrajectoryMode(t, label == options.labels.end() ? nullptr : &label->second));
        const TrajectoryMode &m = a.perTrajectory.back();
        in.deviated.push_back(char(m.deviating));
        in.onset.push_back(m.onset);
        in.tag.push_back(m.mode);
    }
    const ModeDiscovery d = discoverModes(dataset, in);
    a.clusterCount = d.clustering.k;
    a.criterion = d.clustering.criterion;
    a.silhouette = d.clustering.silhouette;
    a.purity = d.purity;
    a.adjustedRand = d.adjustedRand;
    a.clustered = int(d.trajectories.size());
    a.tagged = d.tagged;
    for (size_t j = 0; j < d.clustering.names.size(); ++j) {
        a.clusterNames << d.clustering.names[j];
        a.clusterDescriptions << (j < d.clustering.descriptions.size() ? d.clustering.descriptions[j] : QString());
    }
    std::map<QString, int> present;
    for (size_t i = 0; i < a.perTrajectory.size(); ++i) {
        TrajectoryMode &m = a.perTrajectory[i];
        if (!m.deviating)
            continue;
        ++a.deviating;
        if (m.mode.isEmpty()) {
            m.mode = d.suggestionByTrajectory[i].isEmpty() ? QStringLiteral("other") : d.suggestionByTrajectory[i];
            m.modeSource = ModeSource::Discovery;
        }
        ++present[m.mode];
    }
    for (const QString &mode : orderedModes(present)) {
        ModeCount c;
        c.mode = mode;
        for (const TrajectoryMode &m : a.perTrajectory)
            if (m.deviating && m.mode == mode) {
                ++c.count;
                ++c.bySource[m.modeSource];
            }
        a.counts.push_back(c);
        a.representatives.push_back(pickRepresentative(dataset, a.perTrajectory, mode));
    }
    if (!data.hasTimestampLabels)
        a.notes << QStringLiteral("the data has no timestamp labels: methods that train on them are not applicable");

    const ExperimentSplit split = makeExperimentSplit(dataset, options.seed);
    ExperimentOptions eo = options.experiment;
    eo.seed = options.seed;
    auto cancelled = [&] { return eo.cancel && eo.cancel->load(); };
    for (const QString &method : methods) {
        step(method);
        const MethodOutput out = runMethod(method, data, split, eo);
        if (cancelled())
            throw Cancelled{};
        a.methods.push_back(evaluateMethod(method, out, data, split, a));
    }
    if (!options.modelPath.isEmpty()) {
        step(QFileInfo(options.modelPath).fileName());
        a.methods.push_back(evaluateMethod(QFileInfo(options.modelPath).fileName(),
                                           scoreModel(options.modelPath, data, split), data, split, a));
    }
    reportProgress(progress, total, total, QStringLiteral("%1: done").arg(a.dataset));
    return a;
}

} // namespace failurespot
