#include "datasetarrays.h"

#include "data/dataerror.h"
#include "eval/metrics.h"
#include "signals/weaksupervision.h"


namespace failurespot {

namespace {

// The named per-step signals as the feature matrix: one column per name, in signalNames order.
StackedFeatures stackSignals(const RolloutDataset &dataset, const ProgressCallback &progress)
{
    const QStringList &names = dataset.info().signalNames;
    if (names.isEmpty())
        throw DataError(dataset.info().path, QString(), QStringLiteral("vla/signals"),
                        QStringLiteral("features from the signals need named per-step signals (vla/signals/<name>), "
                                       "and this dataset has none"));
    StackedFeatures s;
    s.offsets.push_back(0);
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        s.trajectories.push_back(t.index);
        s.offsets.push_back(s.offsets.back() + t.numTimestamps);
    }
    s.rows.resize(s.offsets.back(), names.size());
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (!reportProgress(progress, t.index, dataset.size(), QStringLiteral("loading signals")))
            throw Cancelled{};
        const TrajectoryData d = dataset.loadTrajectory(t.index);
        for (int c = 0; c < names.size(); ++c) {
            const auto it = d.signals.find(names[c]);
            if (it == d.signals.end() || it->second.size() != t.numTimestamps)
                throw DataError(dataset.info().path, t.key, QStringLiteral("vla/signals/") + names[c],
                                QStringLiteral("needs T = %1 values, one per timestamp").arg(t.numTimestamps));
            s.rows.block(s.offsets[size_t(t.index)], c, t.numTimestamps, 1) = it->second;
        }
    }
    reportProgress(progress, dataset.size(), dataset.size(), QStringLiteral("loading signals"));
    return s;
}

// The stacked matrix's layout for the policy features, allocated but not filled: the one pass
// over the file below copies each trajectory's features in as it reads the trajectory.
StackedFeatures featureLayout(const RolloutDataset &dataset)
{
    StackedFeatures s;
    s.offsets.push_back(0);
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (!t.hasFeatures)
            throw DataError(dataset.info().path, t.key, QStringLiteral("vla/features"),
                            QStringLiteral("a detector needs the policy's features, and this trajectory has none"));
        s.trajectories.push_back(t.index);
        s.offsets.push_back(s.offsets.back() + t.numTimestamps);
    }
    s.rows.resize(s.offsets.back(), dataset.info().featureDim);
    return s;
}

} // namespace

DatasetArrays loadDatasetArrays(const RolloutDataset &dataset, const ProgressCallback &progress, bool requireActionSignals,
                                  FeatureSource features)
{
    DatasetArrays d;
    d.dataset = &dataset;
    const bool policyFeatures = features == FeatureSource::Policy;
    d.features = policyFeatures ? featureLayout(dataset) : stackSignals(dataset, progress);
    d.hasTimestampLabels = true;
    d.hasOverlappingChunks = dataset.info().chunkSize > dataset.info().execSteps;
    d.actprobeInputs.resize(d.features.rows.rows(), 3);
    std::vector<std::pair<int, int>> lengths;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (policyFeatures && !reportProgress(progress, t.index, dataset.size(), QStringLiteral("loading features")))
            throw Cancelled{};
        TrajectoryData data = dataset.loadTrajectory(t.index);
        const int begin = d.features.offsets[size_t(t.index)];
        if (policyFeatures) {
            if (data.features.rows() != t.numTimestamps || data.features.cols() != d.features.rows.cols())
                throw DataError(dataset.info().path, t.key, QStringLiteral("vla/features"), QStringLiteral("shape differs from the metadata"));
            d.features.rows.middleRows(begin, t.numTimestamps) = data.features;
        }
        ActionSignals s;
        try {
            s = signalsForTrajectory(dataset.info(), t, data);
        } catch (const DataError &) {
            // The one DataError it throws: neither chunks nor the chunk_mse/action_norm signals.
            if (requireActionSignals)
                throw;
            const Eigen::VectorXf zero = Eigen::VectorXf::Zero(t.numTimestamps);
            s = {zero, zero, zero};
            d.hasActionSignals = false;
        }
        for (int k = 0; k < t.numTimestamps; ++k)
            d.actprobeInputs.row(begin + k) << s.execMagnitude[k], s.consistency[k], float(k) / 100.0f;
        d.signals.push_back(std::move(s));
        data.features = RowMatrixXf();
        data.signals.clear();
        d.actions.push_back(std::move(data));
        d.failed.push_back(t.hasSuccess && !t.success);
        d.task.push_back(t.taskId);
        d.tDev.push_back(t.gtTDev);
        d.hasTimestampLabels = d.hasTimestampLabels && t.hasGroundTruth;
        lengths.emplace_back(t.taskId, t.numTimestamps);
    }
    if (policyFeatures)
        reportProgress(progress, dataset.size(), dataset.size(), QStringLiteral("loading features"));
    d.taskMinSteps = taskMinimumSteps(lengths);
    if (d.hasTimestampLabels) {
        d.groundTruth.resize(d.features.rows.rows());
        for (const TrajectoryInfo &t : dataset.trajectories())
            d.groundTruth.segment(d.features.offsets[size_t(t.index)], t.numTimestamps) =
                timestepLabels(t.numTimestamps, d.failed[size_t(t.index)], t.gtTDev, t.gtTRec);
    }
    return d;
}

} // namespace failurespot
