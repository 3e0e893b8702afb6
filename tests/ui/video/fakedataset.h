#pragma once

#include "data/dataerror.h"
#include "data/rolloutdataset.h"

#include <QSet>
#include <QThread>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace failurespot {

// An in-memory dataset whose frames can be slow, can fail, can be held back until released,
// and which records the threads that decode, so tests can see what the prefetcher does.
class FakeDataset : public RolloutDataset
{
public:
    explicit FakeDataset(int trajectories = 2, int frames = 50)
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
            m_trajectories.push_back(t);
        }
    }

    TrajectoryData loadTrajectory(int) const override { return {}; }

    // The pixel value that identifies (trajectory, frame).
    static cv::Vec3b colour(int index, int frameIndex)
    {
        return {uchar(frameIndex % 256), uchar(index * 50), uchar(7)};
    }

    std::atomic<int> delayMs{0};
    std::atomic<bool> hold{false};
    std::atomic<int> failFrame{-1};
    mutable std::atomic<int> inFlight{0};
    mutable std::atomic<int> decoded{0};

    bool decodedOn(QThread *thread) const
    {
        std::lock_guard lock(m_threadsMutex);
        return m_threads.contains(thread);
    }

protected:
    cv::Mat readFrame(int index, int frameIndex) const override
    {
        ++inFlight;
        {
            std::lock_guard lock(m_threadsMutex);
            m_threads.insert(QThread::currentThread());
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
        return cv::Mat(4, 6, CV_8UC3, cv::Scalar(colour(index, frameIndex)));
    }

private:
    mutable std::mutex m_threadsMutex;
    mutable QSet<QThread *> m_threads;
};

} // namespace failurespot
