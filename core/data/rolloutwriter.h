#pragma once

#include "trajectory.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace H5 {
class H5File;
}

namespace failurespot {

// RGB frames of one trajectory, N x h x w x 3 contiguous uint8 (row-major), not owned.
struct FrameBlock
{
    const std::uint8_t *rgb = nullptr;
    int count = 0;
    int height = 0;
    int width = 0;
};

// One camera's frames for the writer: stored as obs/<name>_rgb ("agentview" is LIBERO's
// obs/agentview_rgb, the default camera).
struct CameraFrames
{
    QString name;
    FrameBlock frames;
};

// Writes the project's rollout format (docs/data-format.md) one trajectory at a time, so a
// simulator can stream without holding the dataset. Datasets are chunked and compressed so
// one trajectory or one frame reads without touching the rest. The file is written under a
// temporary name and renamed on finish(), so a reader never sees a half-written file.
// Errors are DataError naming the file.
class RolloutWriter
{
public:
    RolloutWriter(const QString &path, const DatasetInfo &info);
    ~RolloutWriter();

    // `info.key` names the group; frames are optional (pass an empty block for none) and are
    // the default camera, "agentview". An external video is named by info.frameSource ==
    // ExternalVideo and info.frameLocation (relative to the file); further external cameras by
    // info.cameras entries after the first whose source is ExternalVideo (`video_<name>`).
    void writeTrajectory(const TrajectoryInfo &info, const TrajectoryData &data,
                         const FrameBlock &frames = {});
    // Several in-file cameras, the default first; every block has one frame per env step.
    void writeTrajectory(const TrajectoryInfo &info, const TrajectoryData &data,
                         const std::vector<CameraFrames> &cameras);
    void finish();

    // gzip level for frames and arrays; 0 disables compression.
    void setCompressionLevel(int level) { m_level = level; }

private:
    void check(const TrajectoryInfo &info, const TrajectoryData &data,
               const std::vector<CameraFrames> &cameras) const;

    QString m_path;
    QString m_temporaryPath;
    DatasetInfo m_info;
    std::unique_ptr<H5::H5File> m_file;
    int m_level = 4;
    long long m_totalSamples = 0;
    bool m_finished = false;
};

} // namespace failurespot
