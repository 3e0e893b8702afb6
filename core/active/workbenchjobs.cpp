#include "workbenchjobs.h"

#include "eval/auroc.h"
#include "signals/weaksupervision.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

TrainingResult pretrainOnPseudoLabels(const ExperimentData &d, const std::vector<int> &pool, const DetectorConfig &config,
                                      const TrainingOptions &options, const TrainingSet *validation, const TrainingCallback &callback)
{
    std::vector<ActionSignals> signals;
    std::vector<int> failed;
    for (int i : pool) {
        signals.push_back(d.signals[size_t(i)]);
        failed.push_back(d.dataset->trajectory(i).hasSuccess ? d.failed[size_t(i)] : -1);
    }
    const WeakSupervision weak = fitWeakSupervision(signals, failed);
    TrainingSet set = emptyTrainingSet(d);
    for (int i : pool) {
        set.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = pseudoLabels(d.signals[size_t(i)], weak);
        set.labeled[size_t(i)] = 1;
    }
    TrainingResult r = trainDetector(config, LabelSource::Weak, set, validation, options, callback);
    r.detector.weak = weak;
    return r;
}

TrainingResult fineTuneOnLabels(const ExperimentData &d, const std::vector<int> &trajectories, const WorkbenchLabels &labels,
                                const Detector &start, const TrainingOptions &options, const TrainingSet *validation,
                                const TrainingCallback &callback, int *used)
{
    TrainingSet set = emptyTrainingSet(d);
    int count = 0;
    for (int i : trajectories) {
        if (!labels.human.count(i))
            continue;
        set.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = labels.labels(d, i);
        set.labeled[size_t(i)] = 1;
        set.failed[size_t(i)] = labels.failed(d, i);
        ++count;
    }
    if (used)
        *used = count;
    return trainDetector(start.config, LabelSource::Timestamp, set, validation, options, callback, &start);
}

HeldOutBand calibrateOnHeldOutSuccesses(const ExperimentData &d, const std::vector<int> &evaluation, const WorkbenchLabels &labels,
                                        const std::vector<Eigen::VectorXf> &scores, double alpha, unsigned seed)
{
    HeldOutBand b;
    int longest = 0;
    for (const Eigen::VectorXf &s : scores)
        longest = std::max(longest, int(s.size()));
    std::vector<Eigen::VectorXf> curves;
    for (int i : evaluation)
        if (!labels.failed(d, i) && (labels.human.count(i) || d.dataset->trajectory(i).hasSuccess))
            curves.push_back(scores[size_t(i)]);
    if (curves.size() < 4) {
        b.note = QStringLiteral("no band: %1 held-out successes, at least 4 are needed").arg(curves.size());
        return b;
    }
    b.band = calibrateBand(curves, alpha, BandQuantile::Rank, seed, longest);
    b.note = QStringLiteral("calibrated on %1 held-out successes (rank quantile, alpha = %2)").arg(curves.size()).arg(alpha);
    if (!std::isfinite(b.band->h)) {
        // Too few calibration curves for the finite-sample rank at this alpha: the band would
        // be infinite and never alarm. The interpolated quantile still gives one.
        b.band = calibrateBand(curves, alpha, BandQuantile::Linear, seed, longest);
        b.note = QStringLiteral("calibrated on %1 held-out successes (linear quantile, alpha = %2: too few "
                                "for the rank quantile's guarantee)")
                     .arg(curves.size()).arg(alpha);
    }
    return b;
}

HeldOutEvaluation evaluateOnHeldOut(const ExperimentData &d, const std::vector<int> &evaluation, const WorkbenchLabels &labels,
                                    const std::vector<Eigen::VectorXf> &scores)
{
    HeldOutEvaluation e;
    std::vector<double> stepScores, trajectoryScores;
    std::vector<int> stepLabels, trajectoryLabels;
    bool anyHuman = false, anyTruth = false;
    for (int i : evaluation) {
        const Eigen::VectorXf &p = scores[size_t(i)];
        if (labels.known(d, i)) {
            const Eigen::VectorXf y = labels.labels(d, i);
            for (Eigen::Index t = 0; t < p.size(); ++t) {
                stepScores.push_back(p[t]);
                stepLabels.push_back(y[t] >= 0.5f);
            }
            (labels.human.count(i) ? anyHuman : anyTruth) = true;
        } else if (!d.dataset->trajectory(i).hasSuccess) {
            continue;
        }
        const auto limit = d.taskMinSteps.find(d.task[size_t(i)]);
        const Eigen::Index upTo = limit == d.taskMinSteps.end() ? p.size() : std::min<Eigen::Index>(p.size(), limit->second);
        trajectoryScores.push_back(upTo > 0 ? double(p.head(upTo).maxCoeff()) : 0.0);
        trajectoryLabels.push_back(labels.failed(d, i));
        ++e.evaluated;
    }
    e.timestampAuroc = auroc(stepScores, stepLabels);
    e.trajectoryAuroc = auroc(trajectoryScores, trajectoryLabels);
    e.source = anyHuman && anyTruth ? QStringLiteral("human labels and ground truth")
               : anyHuman           ? QStringLiteral("human labels")
               : anyTruth           ? QStringLiteral("ground truth")
                                    : QStringLiteral("recorded outcomes");
    return e;
}

} // namespace failurespot
