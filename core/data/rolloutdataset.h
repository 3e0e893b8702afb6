#pragma once

#include "trajectory.h"

#include <opencv2/core.hpp>

#include <memory>
#include <vector>

namespace failurespot {

class FrameCache;

// A read-only collection of trajectories. Opening reads metadata only; arrays and frames load
// on demand, one trajectory at a time. All methods may be called from any thread (each
// implementation serialises its own file access). Errors are DataError.
class RolloutDataset
{
public:
    virtual ~RolloutDataset();

    const DatasetInfo &info() const { return m_info; }
    const std::vector<TrajectoryInfo> &trajectories() const { return m_trajectories; }
    int size() const { return int(m_trajectories.size()); }
    const TrajectoryInfo &trajectory(int index) const;
    int indexOf(const QString &key) const; // -1 if absent

    virtual TrajectoryData loadTrajectory(int index) const = 0;

    // Frames of trajectory `index`, addressed by frame index (never by time x fps). Returns an
    // RGB, 8-bit, 3-channel image that owns its pixels. Cached (small LRU). These show the
    // default camera (camera 0).
    int frameCount(int index) const { return frameCount(index, 0); }
    cv::Mat frame(int index, int frameIndex) const { return frame(index, 0, frameIndex); }

    // Every camera of trajectory `index`, the default first (TrajectoryInfo::cameras, or one
    // camera for a reader that fills only the default-camera fields). Cameras share the frame
    // index: frame f of every camera is env step f.
    int cameraCount(int index) const;
    QStringList cameraNames(int index) const;
    int frameCount(int index, int camera) const;
    cv::Mat frame(int index, int camera, int frameIndex) const;

    void setFrameCacheCapacity(int frames);

protected:
    RolloutDataset();
    virtual cv::Mat readFrame(int index, int frameIndex) const = 0;
    virtual int readFrameCount(int index) const;
    // Readers with several cameras override these; the defaults serve camera 0 only.
    virtual cv::Mat readCameraFrame(int index, int camera, int frameIndex) const;
    virtual int readCameraFrameCount(int index, int camera) const;

    DatasetInfo m_info;
    std::vector<TrajectoryInfo> m_trajectories;

private:
    std::unique_ptr<FrameCache> m_frameCache;
};

// Opens a native or robomimic/LIBERO/robosuite HDF5 file, the pi0 LIBERO-10 JSON-lines
// folder (or one of its task_N.jsonl files), a LeRobot dataset folder (LerobotDataset), or
// several as one dataset: a folder of .h5/.hdf5 files or of LeRobot datasets, or a
// comma-separated list (RolloutCollection). `featureColumn` (the CLI's --features) names the
// LeRobot per-frame column to use as the features; it is an error for other formats. Throws
// DataError naming the file.
std::unique_ptr<RolloutDataset> openRolloutDataset(const QString &path, const QString &featureColumn = QString());

} // namespace failurespot
