#include "datasetregistration.h"

#include "data/datasetfingerprint.h"

#include <QFileInfo>

namespace failurespot {

std::vector<TrajectoryRecord> trajectoryRecords(const RolloutDataset &dataset)
{
    std::vector<TrajectoryRecord> records;
    records.reserve(size_t(dataset.size()));
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        TrajectoryRecord r{t.key, t.taskId, t.task, t.numTimestamps, std::nullopt};
        if (t.hasSuccess)
            r.success = t.success;
        records.push_back(r);
    }
    return records;
}

QString registerRolloutDataset(LabelStore &store, const RolloutDataset &dataset)
{
    const QString fingerprint = datasetFingerprint(dataset);
    store.registerDataset(fingerprint, QFileInfo(dataset.info().path).absoluteFilePath(), dataset.info().policy,
                          trajectoryRecords(dataset));
    return fingerprint;
}

} // namespace failurespot
