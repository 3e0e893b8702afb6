#include "lerobotdataset.h"

#include "dataerror.h"
#include "lerobotcolumns.h"
#include "parquet/columnarfile.h"
#include "videoframereader.h"

#include <QFileInfo>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace failurespot {

namespace {

// Bookkeeping columns every LeRobot dataset has: not features.
const QStringList kBookkeeping = {QStringLiteral("timestamp"), QStringLiteral("frame_index"),
                                  QStringLiteral("episode_index"), QStringLiteral("index"),
                                  QStringLiteral("task_index")};
const QString kSuccess = QStringLiteral("next.success");
const QString kReward = QStringLiteral("next.reward");
const QString kImagesPrefix = QStringLiteral("observation.images.");

QString cameraName(const QString &key)
{
    return key.startsWith(kImagesPrefix) ? key.mid(kImagesPrefix.size()) : key;
}

} // namespace

QString LerobotDataset::keyOf(int episodeIndex)
{
    return QStringLiteral("episode_%1").arg(episodeIndex);
}

LerobotDataset::LerobotDataset(const QString &path, const QString &featureColumn)
    : m_meta(LerobotMeta::load(path))
{
    m_info.path = path;
    m_info.format = QStringLiteral("lerobot");
    m_info.formatVersion = m_meta.majorVersion;
    m_info.chunkSize = 1;
    m_info.execSteps = 1;
    m_action = m_meta.feature(QStringLiteral("action"));
    if (m_action && !m_action->isNumeric())
        m_action = nullptr;
    m_info.actionDim = m_action ? m_action->width() : 0;
    chooseFeatures(featureColumn);
    for (const LerobotFeature &f : m_meta.features)
        if (f.isCamera())
            m_info.cameraNames << cameraName(f.key);
    for (const LerobotEpisode &e : m_meta.episodes)
        addEpisode(e);
    readOutcomes();

    m_info.notes << QStringLiteral("LeRobot %1 dataset%2, %3 fps; each episode is a trajectory, each frame a timestamp")
                        .arg(m_meta.version, m_meta.robotType.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(m_meta.robotType))
                        .arg(m_meta.fps);
    int withoutVideo = 0;
    for (const TrajectoryInfo &t : m_trajectories)
        withoutVideo += t.cameras.size() < size_t(m_info.cameraNames.size());
    if (withoutVideo > 0)
        m_info.notes << QStringLiteral("%1 of %2 episodes lack some video files: they open without that video")
                            .arg(withoutVideo).arg(m_trajectories.size());
}

LerobotDataset::~LerobotDataset() = default;

QStringList LerobotDataset::featureColumnChoices(const LerobotMeta &meta)
{
    QStringList keys;
    for (const LerobotFeature &f : meta.features)
        if (f.isNumeric() && !kBookkeeping.contains(f.key) && !f.key.startsWith(QStringLiteral("next.")))
            keys << f.key;
    return keys;
}

void LerobotDataset::chooseFeatures(const QString &featureColumn)
{
    const QString info = m_meta.root + QStringLiteral("/meta/info.json");
    if (!featureColumn.isEmpty()) {
        const LerobotFeature *f = m_meta.feature(featureColumn);
        if (!f)
            throw DataError(info, QString(), QStringLiteral("features.%1").arg(featureColumn),
                            QStringLiteral("no such feature: --features names a per-frame column of info.json"));
        if (!f->isNumeric())
            throw DataError(info, QString(), QStringLiteral("features.%1").arg(featureColumn),
                            QStringLiteral("has dtype %1: the detector's features must be numbers").arg(f->dtype));
        m_featureColumns.push_back(f);
    } else {
        for (const QString &key : featureColumnChoices(m_meta))
            m_featureColumns.push_back(m_meta.feature(key));
    }
    if (m_featureColumns.empty())
        throw DataError(info, QString(), QStringLiteral("features"),
                        QStringLiteral("no numeric per-frame feature (observation.state, action, ...) to read"));
    for (const LerobotFeature *f : m_featureColumns) {
        if (f == m_action)
            m_actionOffset = m_info.featureDim;
        m_info.featureFields << f->key;
        m_info.featureWidths.push_back(f->width());
        m_info.featureDim += f->width();
    }
}

void LerobotDataset::addEpisode(const LerobotEpisode &e)
{
    TrajectoryInfo t;
    t.index = int(m_trajectories.size());
    t.key = keyOf(e.index);
    t.taskId = e.taskIndex;
    t.task = e.tasks.isEmpty() ? m_meta.tasks.value(e.taskIndex) : e.tasks.first();
    t.numSamples = e.length;
    t.numTimestamps = e.length;
    t.hasFeatures = true;
    t.hasActions = m_action != nullptr;
    t.hasSuccess = e.success >= 0;
    t.success = e.success == 1;
    if (!QFileInfo::exists(e.dataFile))
        t.problems << DataError::format(e.dataFile, t.key, QStringLiteral("data_path"), QStringLiteral("the episode's data file is missing"));
    for (const LerobotFeature &f : m_meta.features) {
        if (!f.isCamera())
            continue;
        CameraInfo c;
        c.name = cameraName(f.key);
        c.field = f.key;
        if (f.dtype == QLatin1String("image")) {
            c.source = FrameSource::InFile;
            c.location = f.key;
        } else {
            const auto video = e.videos.find(f.key);
            if (video == e.videos.end() || !QFileInfo::exists(video->second.path)) {
                const QString file = video == e.videos.end() ? f.key : video->second.path;
                t.notes << QStringLiteral("no video file for camera %1 (%2): opened without it").arg(c.name, file);
                t.missingCameras << QStringLiteral("camera %1: the video file %2 is missing").arg(c.name, file);
                continue;
            }
            c.source = FrameSource::ExternalVideo;
            c.location = video->second.path;
        }
        if (f.shape.size() == 3) { // (height, width, channels)
            c.height = f.shape[0];
            c.width = f.shape[1];
        }
        t.cameras.push_back(c);
    }
    if (!t.cameras.empty()) {
        t.frameSource = t.cameras.front().source;
        t.frameLocation = t.cameras.front().location;
        t.frameWidth = t.cameras.front().width;
        t.frameHeight = t.cameras.front().height;
    }
    m_trajectories.push_back(std::move(t));
}

// An episode-level success field (episodes metadata) wins; else any true next.success frame is
// a success; else a sparse next.reward reaching 1 is. next.done marks an episode's end whatever
// its outcome, so it alone leaves the outcome unknown.
void LerobotDataset::readOutcomes()
{
    const LerobotFeature *success = m_meta.feature(kSuccess);
    const LerobotFeature *reward = success ? nullptr : m_meta.feature(kReward);
    const LerobotFeature *column = success ? success : reward;
    if (!column)
        return;
    for (size_t i = 0; i < m_trajectories.size(); ++i) {
        TrajectoryInfo &t = m_trajectories[i];
        const LerobotEpisode &e = m_meta.episodes[i];
        if (t.hasSuccess || !t.problems.isEmpty())
            continue;
        const std::vector<double> values = readEpisodeScalars(*dataFile(e.dataFile), column->key, e.firstRow, e.length, t.key);
        double best = -INFINITY;
        for (double v : values)
            if (!std::isnan(v))
                best = std::max(best, v);
        t.hasSuccess = std::isfinite(best);
        t.success = success ? best > 0.5 : best >= 1.0;
    }
}

std::shared_ptr<parquet::ColumnarFile> LerobotDataset::dataFile(const QString &path) const
{
    std::lock_guard lock(m_mutex);
    auto &file = m_files[path];
    if (!file)
        file = parquet::openColumnarFile(path);
    return file;
}

std::shared_ptr<VideoFrameReader> LerobotDataset::video(const QString &path) const
{
    std::lock_guard lock(m_mutex);
    auto &reader = m_videos[path];
    if (!reader)
        reader = std::make_shared<VideoFrameReader>(path);
    return reader;
}

RowMatrixXf LerobotDataset::loadColumn(int index, const QString &column) const
{
    const TrajectoryInfo &t = trajectory(index);
    if (!t.problems.isEmpty())
        throw DataError::fromProblem(m_info.path, t.key, t.problems.first());
    const LerobotEpisode &e = m_meta.episodes[size_t(index)];
    const LerobotFeature *f = m_meta.feature(column);
    if (!f || !f->isNumeric())
        throw DataError(m_meta.root + QStringLiteral("/meta/info.json"), t.key, column,
                        QStringLiteral("is not a numeric feature of this dataset"));
    return readEpisodeRows(*dataFile(e.dataFile), column, e.firstRow, e.length, f->width(), t.key);
}

TrajectoryData LerobotDataset::loadTrajectory(int index) const
{
    const TrajectoryInfo &t = trajectory(index);
    TrajectoryData out;
    out.chunkSize = 1;
    out.actionDim = m_info.actionDim;
    // The columns are read before the matrix is allocated: the episode's length and the
    // features' widths are the metadata's claims, and only a read of the data file shows that
    // the rows exist (a few bytes of episodes.jsonl can claim billions of them).
    std::vector<RowMatrixXf> parts;
    parts.reserve(m_featureColumns.size());
    for (const LerobotFeature *f : m_featureColumns)
        parts.push_back(loadColumn(index, f->key));
    out.features.resize(t.numSamples, m_info.featureDim);
    int col = 0;
    for (const RowMatrixXf &part : parts) {
        out.features.middleCols(col, part.cols()) = part;
        col += int(part.cols());
    }
    parts.clear();
    if (m_actionOffset >= 0) // the action is one of the features: no second read
        out.actions = out.features.middleCols(m_actionOffset, m_action->width());
    else if (m_action)
        out.actions = loadColumn(index, m_action->key);
    else
        out.actions.resize(t.numSamples, 0);
    out.chunks = out.actions;
    out.envStep.resize(size_t(t.numSamples));
    for (int i = 0; i < t.numSamples; ++i)
        out.envStep[size_t(i)] = i;
    for (Eigen::Index r = 0; r < out.features.rows(); ++r)
        for (Eigen::Index c = 0; c < out.features.cols(); ++c)
            if (!std::isfinite(out.features(r, c)))
                throw DataError(m_info.path, t.key, m_info.featureFields.join(u'+'),
                                QStringLiteral("frame %1, feature column %2 is not finite").arg(r).arg(c));
    return out;
}

bool LerobotDataset::ownsWholeVideo(int index, int camera) const
{
    const TrajectoryInfo &t = trajectory(index);
    if (camera < 0 || camera >= int(t.cameras.size()) || t.cameras[size_t(camera)].source != FrameSource::ExternalVideo)
        return false;
    const CameraInfo &c = t.cameras[size_t(camera)];
    const LerobotVideoRef &ref = m_meta.episodes[size_t(index)].videos.at(c.field);
    if (ref.fromTimestamp != 0.0)
        return false;
    const std::shared_ptr<VideoFrameReader> reader = video(c.location);
    if (reader->frameCount() != t.numSamples)
        return false;
    const double fps = reader->fps() > 0 ? reader->fps() : m_meta.fps;
    const std::vector<double> &time = timestamps(index);
    for (int f = 0; f < t.numSamples; ++f)
        if (std::lround(time[size_t(f)] * fps) != f)
            return false;
    return true;
}

const std::vector<double> &LerobotDataset::timestamps(int index) const
{
    {
        std::lock_guard lock(m_mutex);
        if (const auto it = m_timestamps.find(index); it != m_timestamps.end())
            return it->second;
    }
    const LerobotEpisode &e = m_meta.episodes[size_t(index)];
    std::vector<double> values = readEpisodeScalars(*dataFile(e.dataFile), QStringLiteral("timestamp"), e.firstRow, e.length,
                                                    m_trajectories[size_t(index)].key);
    std::lock_guard lock(m_mutex);
    return m_timestamps.emplace(index, std::move(values)).first->second;
}

cv::Mat LerobotDataset::readFrame(int index, int frameIndex) const
{
    return readCameraFrame(index, 0, frameIndex);
}

int LerobotDataset::readCameraFrameCount(int index, int) const
{
    return trajectory(index).numSamples;
}

cv::Mat LerobotDataset::readCameraFrame(int index, int camera, int frameIndex) const
{
    const TrajectoryInfo &t = trajectory(index);
    const CameraInfo &c = t.cameras[size_t(camera)];
    if (frameIndex < 0 || frameIndex >= t.numSamples)
        throw DataError(m_info.path, t.key, c.field, QStringLiteral("frame %1 is outside [0, %2)").arg(frameIndex).arg(t.numSamples));
    const LerobotEpisode &e = m_meta.episodes[size_t(index)];
    if (c.source == FrameSource::InFile) {
        const QByteArray bytes = readEpisodeBytes(*dataFile(e.dataFile), c.field, e.firstRow + frameIndex, t.key);
        cv::Mat encoded(1, int(bytes.size()), CV_8UC1, const_cast<char *>(bytes.constData()));
        cv::Mat bgr = cv::imdecode(encoded, cv::IMREAD_COLOR);
        if (bgr.empty())
            throw DataError(e.dataFile, t.key, c.field, QStringLiteral("frame %1 is not a PNG or JPEG image").arg(frameIndex));
        cv::Mat rgb;
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        return rgb;
    }
    // Frame i of the episode is at from_timestamp + timestamp_i in the video file (v3.0 files
    // hold many episodes; v2.1's start at 0).
    const std::shared_ptr<VideoFrameReader> reader = video(c.location);
    const double fps = reader->fps() > 0 ? reader->fps() : m_meta.fps;
    const double time = e.videos.at(c.field).fromTimestamp + timestamps(index)[size_t(frameIndex)];
    const int videoFrame = std::clamp(int(std::lround(time * fps)), 0, std::max(0, reader->frameCount() - 1));
    return reader->frame(videoFrame);
}

} // namespace failurespot
