#include "rolloutdataset.h"

#include "dataerror.h"
#include "framecache.h"
#include "hdf5dataset.h"
#include "lerobotdataset.h"
#include "pi0jsonldataset.h"
#include "rolloutcollection.h"

#include "naturalorder.h"

#include <QDir>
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

int RolloutDataset::cameraCount(int index) const
{
    const TrajectoryInfo &t = trajectory(index);
    if (!t.cameras.empty())
        return int(t.cameras.size());
    return t.frameSource == FrameSource::None ? 0 : 1;
}

QStringList RolloutDataset::cameraNames(int index) const
{
    const TrajectoryInfo &t = trajectory(index);
    QStringList names;
    for (const CameraInfo &c : t.cameras)
        names << c.name;
    if (names.isEmpty() && t.frameSource != FrameSource::None)
        names << QStringLiteral("camera");
    return names;
}

namespace {

void checkCamera(const RolloutDataset &dataset, int index, int camera)
{
    const int count = dataset.cameraCount(index);
    if (camera < 0 || camera >= count)
        throw DataError(dataset.info().path, dataset.trajectory(index).key, QStringLiteral("frames"),
                        count == 0 ? QStringLiteral("this trajectory has no frames or video")
                                   : QStringLiteral("camera %1 is outside [0, %2)").arg(camera).arg(count));
}

} // namespace

int RolloutDataset::frameCount(int index, int camera) const
{
    if (cameraCount(index) == 0)
        return 0;
    checkCamera(*this, index, camera);
    return readCameraFrameCount(index, camera);
}

int RolloutDataset::readFrameCount(int index) const
{
    return trajectory(index).numSamples;
}

// A reader that fills only the default-camera fields has one camera, so frame() and
// frameCount() have already checked that `camera` is 0.
cv::Mat RolloutDataset::readCameraFrame(int index, int, int frameIndex) const
{
    return readFrame(index, frameIndex);
}

int RolloutDataset::readCameraFrameCount(int index, int) const
{
    return readFrameCount(index);
}

cv::Mat RolloutDataset::frame(int index, int camera, int frameIndex) const
{
    checkCamera(*this, index, camera);
    if (auto cached = m_frameCache->find(index, camera, frameIndex))
        return *cached;
    cv::Mat image = readCameraFrame(index, camera, frameIndex);
    m_frameCache->insert(index, camera, frameIndex, image);
    return image;
}

void RolloutDataset::setFrameCacheCapacity(int frames)
{
    m_frameCache->setCapacity(frames);
}

namespace {

// The LeRobot dataset folders directly inside `folder`, in natural order: a folder of several
// datasets opens as one, as a folder of rollout files does.
QStringList lerobotFoldersIn(const QString &folder)
{
    QStringList found;
    const QDir dir(folder);
    for (const QString &name : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        if (LerobotDataset::canOpen(dir.filePath(name)))
            found << dir.filePath(name);
    sortNaturally(found);
    return found;
}

} // namespace

std::unique_ptr<RolloutDataset> openRolloutDataset(const QString &path, const QString &featureColumn)
{
    const QFileInfo file(path);
    if (!file.exists()) {
        // A comma names several files; a file whose own name holds a comma still opens above.
        if (path.contains(u','))
            return std::make_unique<RolloutCollection>(path, RolloutCollection::splitList(path), featureColumn);
        throw DataError(path, QString(), QString(), QStringLiteral("no such file or folder"));
    }
    if (LerobotDataset::canOpen(path))
        return std::make_unique<LerobotDataset>(path, featureColumn);
    // A file dialog picks files: a LeRobot dataset's meta/info.json names its folder.
    if (file.fileName() == QLatin1String("info.json") && file.dir().dirName() == QLatin1String("meta")) {
        const QString root = QFileInfo(file.absolutePath() + QStringLiteral("/..")).canonicalFilePath();
        if (LerobotDataset::canOpen(root))
            return std::make_unique<LerobotDataset>(root, featureColumn);
    }
    if (!featureColumn.isEmpty()) {
        const QStringList folders = file.isDir() ? lerobotFoldersIn(path) : QStringList();
        if (folders.isEmpty())
            throw DataError(path, QString(), QStringLiteral("--features"),
                            QStringLiteral("names a LeRobot column, but this is not a LeRobot dataset (no meta/info.json)"));
        return std::make_unique<RolloutCollection>(path, folders, featureColumn);
    }
    if (Pi0JsonlDataset::canOpen(path))
        return std::make_unique<Pi0JsonlDataset>(path);
    if (file.isDir()) {
        const QStringList files = RolloutCollection::rolloutFilesIn(path);
        if (!files.isEmpty())
            return std::make_unique<RolloutCollection>(path, files);
        const QStringList folders = lerobotFoldersIn(path);
        if (!folders.isEmpty())
            return std::make_unique<RolloutCollection>(path, folders);
        throw DataError(path, QString(), QString(),
                        QStringLiteral("a folder that holds no task_*.jsonl files, no .h5/.hdf5 "
                                       "files and no LeRobot dataset (meta/info.json); open a rollout "
                                       "HDF5 file, a folder of them, a LeRobot dataset folder, or the "
                                       "pi0 LIBERO-10 folder"));
    }
    return std::make_unique<Hdf5Dataset>(path);
}

} // namespace failurespot
