#include "roundjobs.h"

#include "data/dataerror.h"
#include "data/rolloutdataset.h"
#include "model/trajectorymethod.h"
#include "signals/weaksupervision.h"

namespace failurespot {

TrainingResult pretrainOnPseudoLabels(const DatasetArrays &d, const std::vector<int> &trajectories, const DetectorConfig &config,
                                      const TrainingOptions &options, const TrainingSet *validation, const TrainingCallback &callback)
{
    std::vector<ActionSignals> signals;
    std::vector<int> failed;
    for (int i : trajectories) {
        signals.push_back(d.signals[size_t(i)]);
        failed.push_back(d.dataset->trajectory(i).hasSuccess ? d.failed[size_t(i)] : -1);
    }
    const WeakSupervision weak = fitWeakSupervision(signals, failed);
    TrainingSet set = emptyTrainingSet(d);
    for (int i : trajectories) {
        set.targets.segment(d.features.offsets[size_t(i)], d.rows(i)) = pseudoLabels(d.signals[size_t(i)], weak);
        set.labeled[size_t(i)] = 1;
    }
    TrainingResult r = trainDetector(config, LabelSource::Weak, set, validation, options, callback);
    r.detector.weak = weak;
    return r;
}

TrainingResult trainOnTrajectoryLabels(const DatasetArrays &d, const std::vector<int> &trajectories, const QString &method,
                                       const DetectorConfig &config, const TrainingOptions &options, const TrainingCallback &callback)
{
    const std::optional<TrajectoryMethod> chosen = findTrajectoryMethod(method);
    if (!chosen)
        throw DataError(d.dataset->info().path, QString(), QStringLiteral("method"),
                        QStringLiteral("unknown trajectory method '%1'").arg(method));
    TrainingSet set = emptyTrainingSet(d);
    int withOutcome = 0;
    for (int i : trajectories) {
        if (!d.dataset->trajectory(i).hasSuccess)
            continue;
        set.targets.segment(d.features.offsets[size_t(i)], d.rows(i)).setConstant(float(d.failed[size_t(i)]));
        set.labeled[size_t(i)] = 1;
        ++withOutcome;
    }
    if (withOutcome == 0)
        throw DataError(d.dataset->info().path, QString(), QStringLiteral("success"),
                        QStringLiteral("no trajectory has a recorded outcome, and weak supervision needs action chunks, or "
                                       "the chunk_mse and action_norm signals: there is nothing to start a detector from"));
    DetectorConfig head = config;
    if (chosen->head)
        head.kind = *chosen->head;
    TrainingOptions o = options;
    chosen->configure(o);
    TrainingResult r = trainDetector(head, chosen->loss, set, nullptr, o, callback);
    r.detector.method = chosen->name;
    return r;
}

TrainingResult fineTuneOnLabels(const DatasetArrays &d, const std::vector<int> &trajectories, const KnownLabels &labels,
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

} // namespace failurespot
