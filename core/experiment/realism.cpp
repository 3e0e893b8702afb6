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

void checkRealismReplicates(const std::vector<const RolloutDataset *> &replicates)
{
    const auto tasks = [](const RolloutDataset &d) {
        std::set<int> ids;
        for (const TrajectoryInfo &t : d.trajectories())
            ids.insert(t.taskId);
        return ids;
    };
    if (replicates.empty())
        return;
    const RolloutDataset &first = *replicates.front();
    const std::set<int> firstTasks = tasks(first);
    std::set<QString> paths;
    for (const RolloutDataset *d : replicates) {
        const QString &path = d->info().path;
        if (!paths.insert(path).second)
            throw DataError(path, QString(), QString(), QStringLiteral("given twice as a replicate: replicates are different files of one source"));
        if (tasks(*d) != firstTasks)
            throw DataError(path, QString(), QStringLiteral("task_id"),
                            QStringLiteral("other tasks than the first replicate %1: replicates of one source share their tasks").arg(first.info().path));
        if (d->info().featureDim != first.info().featureDim)
            throw DataError(path, QString(), QLatin1String(format::kFeatures),
                            QStringLiteral("%1 features, the first replicate %2 has %3").arg(d->info().featureDim).arg(first.info().path).arg(first.info().featureDim));
    }
}

RealismReport computeRealism(const RolloutDataset &dataset, const RealismOptions &options, const ProgressCallback &progress)
{
    checkRealismInput(dataset);
    // Files without any action signal still get statistics 1 to 5; only 6 is then n/a.
    const DatasetArrays data = loadDatasetArrays(dataset, progress, false);
    return computeRealism(data, options, progress);
}

RealismReport computeRealism(const DatasetArrays &data, const RealismOptions &options, const ProgressCallback &progress)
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
    if (options.resamples > 0)
        r.resamples = resampleRealism(data, options.resamples, options.resampleSeed, progress);
    return r;
}

} // namespace failurespot
