#pragma once

#include "data/dataerror.h"
#include "data/rolloutdataset.h"

#include <QSet>
#include <QThread>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace failurespot {

// An in-memory dataset whose frames can be slow, can fail, can be held back until released,
// and which records the threads that decode, so tests can see what the prefetcher does.
class FakeDataset : public RolloutDataset
{
public:
    // `cameras` names the cameras of every trajectory; empty: one camera given only by the
    // default-camera fields, as a reader that predates cameras fills them.
    explicit FakeDataset(int trajectories = 2, int frames = 50, const QStringList &cameras = {})
    {
        m_info.path = QStringLiteral("fake.h5");
        for (int i = 0; i < trajectories; ++i) {
            TrajectoryInfo t;
            t.index = i;
            t.key = QStringLiteral("demo_%1").arg(i);
            t.numSamples = frames;
            t.frameSource = frames > 0 ? FrameSource::InFile : FrameSource::None;
            t.frameWidth = 6;
            t.frameHeight = 4;
            for (const QString &name : cameras)
                t.cameras.push_back({name, t.frameSource, name, 6, 4, name});
            m_trajectories.push_back(t);
        }
    }

    TrajectoryData loadTrajectory(int) const override { return {}; }

    // The pixel value that identifies (trajectory, camera, frame).
    static cv::Vec3b colour(int index, int frameIndex, int camera = 0)
    {
        return {uchar(frameIndex % 256), uchar(index * 50), uchar(7 + 40 * camera)};
    }

    std::atomic<int> delayMs{0};
    std::atomic<bool> hold{false};
    std::atomic<int> failFrame{-1};
    mutable std::atomic<int> inFlight{0};
    mutable std::atomic<int> decoded{0};

    // (camera, frame) in decoding order.
    std::vector<std::pair<int, int>> decodeOrder() const
    {
        std::lock_guard lock(m_threadsMutex);
        return m_order;
    }

    bool decodedOn(QThread *thread) const
    {
        std::lock_guard lock(m_threadsMutex);
        return m_threads.contains(thread);
    }

protected:
    cv::Mat readFrame(int index, int frameIndex) const override { return readCameraFrame(index, 0, frameIndex); }
    cv::Mat readCameraFrame(int index, int camera, int frameIndex) const override
    {
        ++inFlight;
        {
            std::lock_guard lock(m_threadsMutex);
            m_threads.insert(QThread::currentThread());
            m_order.emplace_back(camera, frameIndex);
        }
        // Bounded so a test that forgets to release cannot hang the suite.
        for (int i = 0; hold && i < 500; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs.load()));
        ++decoded;
        --inFlight;
        if (frameIndex == failFrame)
            throw DataError(m_info.path, m_trajectories[size_t(index)].key, QStringLiteral("frames"),
                            QStringLiteral("corrupt frame %1").arg(frameIndex));
        return cv::Mat(4, 6, CV_8UC3, cv::Scalar(colour(index, frameIndex, camera)));
    }

private:
    mutable std::mutex m_threadsMutex;
    mutable QSet<QThread *> m_threads;
    mutable std::vector<std::pair<int, int>> m_order;
};

} // namespace failurespot
