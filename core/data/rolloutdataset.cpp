#include "rolloutdataset.h"

#include "dataerror.h"
#include "framecache.h"
#include "hdf5dataset.h"
#include "pi0jsonldataset.h"

#include <QFileInfo>

namespace failurespot {

RolloutDataset::RolloutDataset()
    : m_frameCache(std::make_unique<FrameCache>(64))
{
}

RolloutDataset::~RolloutDataset() = default;

const TrajectoryInfo &RolloutDataset::trajectory(int index) const
{
    if (index < 0 || index >= size())
        throw DataError(m_info.path, QString(), QString(),
                        QStringLiteral("trajectory index %1 is out of range [0, %2)")
                            .arg(index)
                            .arg(size()));
    return m_trajectories[size_t(index)];
}

int RolloutDataset::indexOf(const QString &key) const
{
    for (const TrajectoryInfo &t : m_trajectories) {
        if (t.key == key)
            return t.index;
    }
    return -1;
}

int RolloutDataset::frameCount(int index) const
{
    const TrajectoryInfo &t = trajectory(index);
    if (t.frameSource == FrameSource::None)
        return 0;
    return readFrameCount(index);
}

int RolloutDataset::readFrameCount(int index) const
{
    return trajectory(index).numSamples;
}

cv::Mat RolloutDataset::frame(int index, int frameIndex) const
{
    const TrajectoryInfo &t = trajectory(index);
    if (t.frameSource == FrameSource::None)
        throw DataError(m_info.path, t.key, QStringLiteral("frames"),
                        QStringLiteral("this trajectory has no frames or video"));
    if (auto cached = m_frameCache->find(index, frameIndex))
        return *cached;
    cv::Mat image = readFrame(index, frameIndex);
    m_frameCache->insert(index, frameIndex, image);
    return image;
}

void RolloutDataset::setFrameCacheCapacity(int frames)
{
    m_frameCache->setCapacity(frames);
}

std::unique_ptr<RolloutDataset> openRolloutDataset(const QString &path)
{
    const QFileInfo file(path);
    if (!file.exists())
        throw DataError(path, QString(), QString(), QStringLiteral("no such file or folder"));
    if (Pi0JsonlDataset::canOpen(path))
        return std::make_unique<Pi0JsonlDataset>(path);
    if (file.isDir())
        throw DataError(path, QString(), QString(),
                        QStringLiteral("a folder that holds no task_*.jsonl files; open a rollout "
                                       "HDF5 file or the pi0 LIBERO-10 folder"));
    return std::make_unique<Hdf5Dataset>(path);
}

} // namespace failurespot
