#include "workbenchtraining.h"

#include "active/selection.h"
#include "data/progress.h"
#include "data/rolloutdataset.h"
#include "eval/auroc.h"
#include "model/experimentdata.h"
#include "model/trainingdata.h"
#include "signals/weaksupervision.h"

#include <QCryptographicHash>

#include <algorithm>
#include <cmath>
#include <map>

namespace failurespot {

namespace {

quint64 keyHash(const QString &key)
{
    const QByteArray digest = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha256);
    quint64 h = 0;
    for (int i = 0; i < 8; ++i)
        h = (h << 8) | quint8(digest[i]);
    return h;
}

// Per-row targets and a labeled mask for the trajectories whose timestamp labels are known:
// the human label when there is one, else the file's ground truth.
struct LabelTable
{
    std::map<int, HumanLabel> human; // dataset index -> label

    bool known(const ExperimentData &d, int i) const { return human.count(i) || d.hasTimestampLabels; }
    bool failed(const ExperimentData &d, int i) const
    {
        const auto it = human.find(i);
        return it != human.end() ? it->second.failed : d.failed[size_t(i)] != 0;
    }
    Eigen::VectorXf labels(const ExperimentData &d, int i) const
    {
        const auto it = human.find(i);
        if (it != human.end())
            return timestepLabels(d.rows(i), it->second.failed, it->second.tDev, it->second.tRec);
        return d.groundTruth.segment(d.features.offsets[size_t(i)], d.rows(i));
    }
};

TrainingSet trainingSet(const ExperimentData &d)
{
    TrainingSet t;
    t.features = &d.features.rows;
    t.offsets = d.features.offsets;
    t.targets = Eigen::VectorXf::Zero(d.features.rows.rows());
    t.failed = d.failed;
    t.labeled.assign(d.failed.size(), 0);
    return t;
}

void setLabels(TrainingSet &set, const ExperimentData &d, const LabelTable &table, const std::vector<int> &which)
{
    for (int i : which) {
        if (!table.known(d, i))
            continue;
        set.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = table.labels(d, i);
        set.labeled[size_t(i)] = 1;
        set.failed[size_t(i)] = table.failed(d, i);
    }
}

bool anyLabeled(const TrainingSet &set)
{
    return std::any_of(set.labeled.begin(), set.labeled.end(), [](char c) { return c != 0; });
}

// Failure modes of the current model: discovery after each onset (the annotator's, else the
// detected one), then the per-mode table over every trajectory the detector was not fine-tuned
// on whose labels are known (tag, else the simulator's mode, else the suggestion).
void analyseModes(const ExperimentData &d, const WorkbenchSplit &split, const LabelTable &table,
                  const WorkbenchTrainingRequest &request, WorkbenchModel &m)
{
    const int n = int(d.failed.size());
    std::vector<char> trainedOn(size_t(n), 0);
    if (m.labels > 0 || m.phase == QLatin1String("loaded")) // a loaded version was tuned on the labels there are
        for (int i : split.pool)
            trainedOn[size_t(i)] = table.human.count(i) > 0;
    ModeDiscoveryInput input;
    input.signals = &d.signals;
    input.seed = request.seed;
    for (int i = 0; i < n; ++i) {
        const auto human = table.human.find(i);
        const bool labeled = human != table.human.end();
        input.deviated.push_back(labeled ? (human->second.failed || human->second.tDev >= 0) : d.failed[size_t(i)] != 0);
        input.onset.push_back(labeled && human->second.tDev >= 0 ? human->second.tDev : m.detectedOnset[size_t(i)]);
        input.tag.push_back(labeled ? human->second.mode : QString());
    }
    m.modes = discoverModes(*d.dataset, input);
    m.suggestedMode = m.modes.suggestionByTrajectory;
    if (!m.band) {
        m.perModeNote = QStringLiteral("no band, so no alarms to count");
        return;
    }
    std::vector<EvaluatedTrajectory> evaluated;
    std::vector<QString> modes;
    for (int i = 0; i < n; ++i) {
        const auto human = table.human.find(i);
        if (trainedOn[size_t(i)] || !table.known(d, i))
            continue;
        EvaluatedTrajectory t;
        t.key = d.dataset->trajectory(i).key;
        t.task = d.task[size_t(i)];
        t.failed = table.failed(d, i);
        t.tDev = human != table.human.end() ? human->second.tDev : d.tDev[size_t(i)];
        t.scores = m.scores[size_t(i)];
        t.labels = table.labels(d, i);
        const bool deviates = t.failed || t.tDev >= 0;
        QString mode;
        if (deviates) {
            mode = human != table.human.end() ? human->second.mode : QString();
            const QString &truth = d.dataset->trajectory(i).gtMode;
            if (mode.isEmpty() && !truth.isEmpty() && truth != QLatin1String("none"))
                mode = truth;
            if (mode.isEmpty())
                mode = m.suggestedMode[size_t(i)];
            if (mode.isEmpty())
                mode = QStringLiteral("other");
        }
        evaluated.push_back(std::move(t));
        modes.push_back(mode);
    }
    m.perMode = perModeMetrics(evaluated, modes, *m.band);
}

} // namespace

WorkbenchSplit makeWorkbenchSplit(const RolloutDataset &dataset, double heldOutFraction)
{
    // Within each recorded outcome, order by key hash and hold out the first share, alternating
    // validation and evaluation, so both halves see successes and failures.
    std::map<int, std::vector<std::pair<quint64, int>>> byOutcome;
    for (const TrajectoryInfo &t : dataset.trajectories())
        byOutcome[t.hasSuccess ? int(t.success) : -1].emplace_back(keyHash(t.key), t.index);
    WorkbenchSplit s;
    for (auto &[outcome, members] : byOutcome) {
        std::sort(members.begin(), members.end());
        const size_t held = size_t(std::floor(heldOutFraction * double(members.size()) + 0.5));
        for (size_t k = 0; k < members.size(); ++k) {
            std::vector<int> &to = k >= held ? s.pool : (k % 2 == 0 ? s.evaluation : s.validation);
            to.push_back(members[k].second);
        }
    }
    for (auto *v : {&s.pool, &s.validation, &s.evaluation})
        std::sort(v->begin(), v->end());
    return s;
}

WorkbenchModel trainWorkbenchModel(const ExperimentData &d, const WorkbenchSplit &split,
                                   const WorkbenchTrainingRequest &request, const WorkbenchProgress &progress,
                                   const std::atomic<bool> *cancel)
{
    WorkbenchModel m;
    LabelTable table;
    for (const HumanLabel &l : request.labels)
        table.human[l.trajectory] = l;

    TrainingSet validation = trainingSet(d);
    setLabels(validation, d, table, split.validation);
    const TrainingSet *validationSet = anyLabeled(validation) ? &validation : nullptr;

    DetectorConfig config;
    config.kind = request.kind;
    config.hiddenLayers = {request.hidden};
    config.lstmHidden = request.hidden;
    TrainingOptions options;
    options.learningRate = request.learningRate;
    options.cancel = cancel;
    auto report = [&](const QString &phase) {
        return [&, phase](const TrainingProgress &p) {
            m.history.push_back(p);
            return !progress || progress(phase, p);
        };
    };

    if (request.scoreOnly && request.current && request.pretrained) {
        m.pretrained = *request.pretrained;
        m.detector = *request.current;
        m.phase = QStringLiteral("loaded");
    } else {
        if (request.pretrained) {
            m.pretrained = *request.pretrained;
        } else {
            std::vector<ActionSignals> signals;
            std::vector<int> failed;
            for (int i : split.pool) {
                signals.push_back(d.signals[size_t(i)]);
                failed.push_back(d.dataset->trajectory(i).hasSuccess ? d.failed[size_t(i)] : -1);
            }
            const WeakSupervision weak = fitWeakSupervision(signals, failed);
            TrainingSet pretrainSet = trainingSet(d);
            for (int i : split.pool) {
                pretrainSet.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = pseudoLabels(d.signals[size_t(i)], weak);
                pretrainSet.labeled[size_t(i)] = 1;
            }
            options.epochs = request.pretrainEpochs > 0 ? request.pretrainEpochs : (request.kind == DetectorKind::Lstm ? 12 : 30);
            options.seed = request.seed * 1000u + 11u;
            TrainingResult r = trainDetector(config, LabelSource::Weak, pretrainSet, validationSet, options,
                                             report(QStringLiteral("weak pretraining")));
            r.detector.weak = weak;
            m.pretrained = std::move(r.detector);
            if (r.cancelled) {
                m.cancelled = true;
                return m;
            }
        }
        m.detector = m.pretrained;
        m.phase = QStringLiteral("weak pretraining");
        TrainingSet fineTune = trainingSet(d);
        for (int i : split.pool) {
            if (!table.human.count(i))
                continue;
            fineTune.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = table.labels(d, i);
            fineTune.labeled[size_t(i)] = 1;
            fineTune.failed[size_t(i)] = table.failed(d, i);
            ++m.labels;
        }
        if (!request.fineTune)
            m.labels = 0;
        if (m.labels > 0) {
            options.epochs = request.fineTuneEpochs;
            options.seed = request.seed * 1000u + 21u;
            TrainingResult r = trainDetector(m.pretrained.config, LabelSource::Timestamp, fineTune, validationSet, options,
                                             report(QStringLiteral("fine-tuning")), &m.pretrained);
            if (r.cancelled) {
                m.cancelled = true;
                return m;
            }
            m.detector = std::move(r.detector);
            m.detector.parent = QStringLiteral("weak pretraining");
            m.phase = QStringLiteral("fine-tuning");
        }
    }
    if (progress && !progress(QStringLiteral("scoring"), {}))
        throw Cancelled();

    const int n = int(d.failed.size());
    int longest = 0;
    for (int i = 0; i < n; ++i) {
        const auto rows = d.features.trajectory(i);
        const Eigen::VectorXf p = m.detector.probabilities(rows);
        m.scores.push_back(m.detector.scoreFromProbabilities(p));
        m.pseudoLabels.push_back(pseudoLabels(d.signals[size_t(i)], m.pretrained.weak));
        m.uncertainty.push_back(trajectoryUncertainty(p, SelectionStrategy::Entropy)); // entropy is of p_t
        longest = std::max(longest, d.rows(i));
    }

    // The band: successes of the evaluation half (by the human label when there is one).
    std::vector<Eigen::VectorXf> curves;
    for (int i : split.evaluation)
        if (!table.failed(d, i) && (table.human.count(i) || d.dataset->trajectory(i).hasSuccess))
            curves.push_back(m.scores[size_t(i)]);
    if (curves.size() >= 4) {
        m.band = calibrateBand(curves, request.alpha, BandQuantile::Rank, request.seed, longest);
        m.bandNote = QStringLiteral("calibrated on %1 held-out successes (rank quantile, alpha = %2)")
                         .arg(curves.size()).arg(request.alpha);
        if (!std::isfinite(m.band->h)) {
            // Too few calibration curves for the finite-sample rank at this alpha: the band
            // would be infinite and never alarm. The interpolated quantile still gives one.
            m.band = calibrateBand(curves, request.alpha, BandQuantile::Linear, request.seed, longest);
            m.bandNote = QStringLiteral("calibrated on %1 held-out successes (linear quantile, alpha = %2: too few "
                                        "for the rank quantile's guarantee)")
                             .arg(curves.size()).arg(request.alpha);
        }
    } else {
        m.bandNote = QStringLiteral("no band: %1 held-out successes, at least 4 are needed").arg(curves.size());
    }
    for (int i = 0; i < n; ++i)
        m.detectedOnset.push_back(m.band ? m.band->firstAlarm(m.scores[size_t(i)]) : -1);

    // Evaluation: timestamp AUROC where per-step labels are known, trajectory AUROC (max p_t
    // before the task's shortest rollout, as the experiments) wherever the outcome is known.
    std::vector<double> stepScores, trajectoryScores;
    std::vector<int> stepLabels, trajectoryLabels;
    bool anyHuman = false, anyTruth = false;
    for (int i : split.evaluation) {
        const Eigen::VectorXf &p = m.scores[size_t(i)];
        if (table.known(d, i)) {
            const Eigen::VectorXf y = table.labels(d, i);
            for (Eigen::Index t = 0; t < p.size(); ++t) {
                stepScores.push_back(p[t]);
                stepLabels.push_back(y[t] >= 0.5f);
            }
            (table.human.count(i) ? anyHuman : anyTruth) = true;
        } else if (!d.dataset->trajectory(i).hasSuccess) {
            continue;
        }
        const auto limit = d.taskMinSteps.find(d.task[size_t(i)]);
        const Eigen::Index upTo = limit == d.taskMinSteps.end() ? p.size() : std::min<Eigen::Index>(p.size(), limit->second);
        trajectoryScores.push_back(upTo > 0 ? double(p.head(upTo).maxCoeff()) : 0.0);
        trajectoryLabels.push_back(table.failed(d, i));
        ++m.evaluated;
    }
    m.timestampAuroc = auroc(stepScores, stepLabels);
    m.trajectoryAuroc = auroc(trajectoryScores, trajectoryLabels);
    m.evaluationSource = anyHuman && anyTruth ? QStringLiteral("human labels and ground truth")
                         : anyHuman           ? QStringLiteral("human labels")
                         : anyTruth           ? QStringLiteral("ground truth")
                                              : QStringLiteral("recorded outcomes");
    analyseModes(d, split, table, request, m);
    return m;
}

} // namespace failurespot
