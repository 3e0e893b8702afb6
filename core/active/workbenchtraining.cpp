#include "workbenchtraining.h"

#include "active/workbenchjobs.h"
#include "data/progress.h"
#include "data/rolloutdataset.h"
#include "model/experimentdata.h"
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

bool anyLabeled(const TrainingSet &set)
{
    return std::any_of(set.labeled.begin(), set.labeled.end(), [](char c) { return c != 0; });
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
    const WorkbenchLabels labels(request.labels);
    TrainingSet validation = emptyTrainingSet(d);
    setLabels(validation, d, labels, split.validation);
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
            options.epochs = request.pretrainEpochs > 0 ? request.pretrainEpochs : (request.kind == DetectorKind::Lstm ? 12 : 30);
            options.seed = request.seed * 1000u + 11u;
            TrainingResult r = pretrainOnPseudoLabels(d, split.pool, config, options, validationSet, report(QStringLiteral("weak pretraining")));
            m.pretrained = std::move(r.detector);
            if (r.cancelled) {
                m.cancelled = true;
                return m;
            }
        }
        m.detector = m.pretrained;
        m.phase = QStringLiteral("weak pretraining");
        int used = 0;
        for (int i : split.pool)
            used += labels.human.count(i) > 0;
        m.labels = request.fineTune ? used : 0;
        if (m.labels > 0) {
            options.epochs = request.fineTuneEpochs;
            options.seed = request.seed * 1000u + 21u;
            TrainingResult r = fineTuneOnLabels(d, split.pool, labels, m.pretrained, options, validationSet,
                                                report(QStringLiteral("fine-tuning")));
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

    std::vector<Eigen::VectorXf> probabilities;
    for (int i = 0; i < int(d.failed.size()); ++i) {
        probabilities.push_back(m.detector.probabilities(d.features.trajectory(i)));
        m.scores.push_back(m.detector.scoreFromProbabilities(probabilities.back()));
        m.pseudoLabels.push_back(pseudoLabels(d.signals[size_t(i)], m.pretrained.weak));
        m.uncertainty.push_back(trajectoryUncertainty(probabilities.back(), SelectionStrategy::Entropy)); // entropy is of p_t
    }
    m.ranking = rankQueue(d, split, labels, probabilities, request.strategy, request.seed, request.budgetFraction);

    HeldOutBand band = calibrateOnHeldOutSuccesses(d, split.evaluation, labels, m.scores, request.alpha, request.seed);
    m.band = std::move(band.band);
    m.bandNote = band.note;
    for (const Eigen::VectorXf &s : m.scores)
        m.detectedOnset.push_back(m.band ? m.band->firstAlarm(s) : -1);

    const HeldOutEvaluation evaluation = evaluateOnHeldOut(d, split.evaluation, labels, m.scores);
    m.timestampAuroc = evaluation.timestampAuroc;
    m.trajectoryAuroc = evaluation.trajectoryAuroc;
    m.evaluated = evaluation.evaluated;
    m.evaluationSource = evaluation.source;
    analyseWorkbenchModes(d, split, labels, request.seed, m);

    // A loaded version was fine-tuned on the pool labels there are: its reference has as many.
    int tuned = m.labels;
    if (m.phase == QLatin1String("loaded"))
        for (int i : split.pool)
            tuned += labels.human.count(i) > 0;
    if (request.randomReference && tuned > 0 && m.phase != QLatin1String("weak pretraining")) {
        if (progress && !progress(QStringLiteral("random reference"), {}))
            throw Cancelled();
        options.epochs = request.fineTuneEpochs;
        options.seed = request.seed * 1000u + 31u;
        m.randomReference = randomReferenceCurve(d, split, labels, m.pretrained, tuned, options, 3, request.seed, cancel);
    }
    return m;
}

} // namespace failurespot
