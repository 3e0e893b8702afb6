#include "hdf5camerascan.h"

#include "hdf5access.h"
#include "hdf5groupscan.h"
#include "naturalorder.h"
#include "rolloutformat.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace failurespot {

using namespace hdf5;

namespace {

// obs/agentview_rgb -> agentview, obs/robot0_eye_in_hand_image -> robot0_eye_in_hand.
QString cameraName(const QString &dataset)
{
    for (const QLatin1String suffix : {QLatin1String("_rgb"), QLatin1String("_image")}) {
        if (dataset.endsWith(suffix) && dataset.size() > suffix.size())
            return dataset.chopped(suffix.size());
    }
    return dataset;
}

bool looksLikeCamera(const QString &dataset)
{
    return dataset.endsWith(QLatin1String("_rgb")) || dataset.endsWith(QLatin1String("_image"));
}

// Lower ranks come first: the datasets today's single-camera files show, then name order.
int defaultRank(const CameraInfo &c)
{
    if (c.location == QLatin1String(format::kFramesLibero))
        return 0;
    if (c.location == QLatin1String(format::kFramesRobomimic))
        return 1;
    return 2;
}

class CameraScan : public Hdf5GroupScan
{
public:
    using Hdf5GroupScan::Hdf5GroupScan;

    void scanInFile(std::vector<CameraInfo> &out)
    {
        const QString obs = QLatin1String(format::kObs);
        if (!linkExists(m_group, obs) || m_group.childObjType(format::kObs) != H5O_TYPE_GROUP)
            return;
        QStringList names = childDatasets(m_group.openGroup(format::kObs));
        sortNaturally(names);
        for (const QString &name : names) {
            const QString field = obs + u'/' + name;
            const bool isDefault = field == QLatin1String(format::kFramesLibero)
                                   || field == QLatin1String(format::kFramesRobomimic);
            // A broken default camera fails the trajectory as it always did; anything else
            // under obs/ that is not an image is simply not a camera.
            const auto reject = [&](const QString &message) {
                if (isDefault)
                    problem(field, message);
                else if (looksLikeCamera(name))
                    note(field, QStringLiteral("not read as a camera: %1").arg(message));
            };
            const H5::DataSet data = m_group.openDataSet(field.toStdString());
            const std::vector<hsize_t> shape = shapeOf(data);
            const H5T_class_t typeClass = data.getTypeClass();
            const size_t typeSize = data.getDataType().getSize();
            if (shape.size() != 4 || shape[3] != 3) {
                reject(QStringLiteral("expected shape (N, h, w, 3), found %1").arg(shapeText(shape)));
                continue;
            }
            if (typeClass != H5T_INTEGER || typeSize != 1) {
                reject(QStringLiteral("wrong dtype: expected uint8, found %1 of %2 bytes")
                           .arg(typeClassName(typeClass))
                           .arg(typeSize));
                continue;
            }
            if (m_info.numSamples > 0 && int(shape[0]) != m_info.numSamples) {
                const QString message = QStringLiteral("%1 frames, but the trajectory has N = %2 env steps")
                                            .arg(shape[0])
                                            .arg(m_info.numSamples);
                if (!isDefault) {
                    note(field, QStringLiteral("not read as a camera: %1").arg(message));
                    continue;
                }
                problem(field, message);
            }
            out.push_back({cameraName(name), FrameSource::InFile, field, int(shape[2]), int(shape[1]), field});
        }
        std::stable_sort(out.begin(), out.end(),
                         [](const CameraInfo &a, const CameraInfo &b) { return defaultRank(a) < defaultRank(b); });
    }

    void scanVideos(std::vector<CameraInfo> &out)
    {
        QStringList attributes;
        for (const QString &name : attributeNames(m_group)) {
            if (name.startsWith(QLatin1String(format::kVideoCameraPrefix)) && name.size() > 6)
                attributes << name;
        }
        sortNaturally(attributes);
        attributes.prepend(QLatin1String(format::kVideo));
        for (const QString &attribute : attributes) {
            const QString field = u'@' + attribute;
            const std::optional<QString> video = string(attribute);
            if (!video || video->isEmpty())
                continue;
            const QString absolute = QFileInfo(m_dataset.path).absoluteDir().absoluteFilePath(*video);
            const QString name = attribute == QLatin1String(format::kVideo)
                                     ? QLatin1String(format::kVideoCameraName)
                                     : attribute.mid(int(qstrlen(format::kVideoCameraPrefix)));
            out.push_back({name, FrameSource::ExternalVideo, absolute, 0, 0, field});
            if (!QFileInfo::exists(absolute))
                note(field, QStringLiteral("video file does not exist: %1").arg(absolute));
        }
    }
};

} // namespace

void scanCameras(const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset)
{
    CameraScan scan(group, t, dataset);
    std::vector<CameraInfo> cameras;
    scan.scanInFile(cameras);
    scan.scanVideos(cameras);
    // Names are what the workbench remembers; one that repeats keeps its source's own name.
    QStringList seen;
    for (CameraInfo &c : cameras) {
        if (seen.contains(c.name))
            c.name = c.field.mid(c.field.lastIndexOf(u'/') + 1).remove(u'@');
        seen << c.name;
        if (!dataset.cameraNames.contains(c.name))
            dataset.cameraNames << c.name;
    }
    if (!cameras.empty()) {
        const CameraInfo &main = cameras.front();
        t.frameSource = main.source;
        t.frameLocation = main.location;
        t.frameWidth = main.width;
        t.frameHeight = main.height;
    }
    t.cameras = std::move(cameras);
}

} // namespace failurespot
