#include "realism.h"

#include "data/dataerror.h"
#include "data/rolloutformat.h"

#include <algorithm>
#include <set>

namespace failurespot {

void checkRealismInput(const RolloutDataset &dataset)
{
    const QString &path = dataset.info().path;
    if (dataset.size() == 0)
        throw DataError(path, QString(), QString(), QStringLiteral("no trajectories"));
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (!t.hasSuccess)
            throw DataError(path, t.key, QLatin1String(format::kSuccess),
                            QStringLiteral("no outcome: the realism statistics compare failures with successes"));
        if (!t.hasFeatures)
            throw DataError(path, t.key, QLatin1String(format::kFeatures),
                            QStringLiteral("no features: the realism statistics are statistics of the policy's features"));
    }
}

RealismReport computeRealism(const RolloutDataset &dataset, const RealismOptions &options, const ProgressCallback &progress)
{
    checkRealismInput(dataset);
    // Files without any action signal still get statistics 1 to 5; only 6 is then n/a.
    const ExperimentData data = loadExperimentData(dataset, progress, false);
    return computeRealism(data, options, progress);
}

RealismReport computeRealism(const ExperimentData &data, const RealismOptions &options, const ProgressCallback &progress)
{
    RealismReport r;
    r.path = data.dataset->info().path;
    r.trajectories = int(data.failed.size());
    r.failures = int(std::count(data.failed.begin(), data.failed.end(), 1));
    r.tasks = int(std::set<int>(data.task.begin(), data.task.end()).size());
    r.featureDim = int(data.features.rows.cols());
    r.rows = data.features.rows.rows();
    r.seeds = options.seeds;
    r.early = earlyPredictability(data, options.seeds, options.training, progress);
    if (!reportProgress(progress, 0, 1, QStringLiteral("feature statistics")))
        throw Cancelled{};
    r.taskShare = taskVarianceShare(data.features, data.task);
    r.effectiveDimension = effectiveDimension(data.features.rows);
    r.smoothness = temporalSmoothness(data.features);
    r.action = actionSide(data);
    reportProgress(progress, 1, 1, QStringLiteral("feature statistics"));
    return r;
}

} // namespace failurespot
