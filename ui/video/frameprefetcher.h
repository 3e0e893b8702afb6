#pragma once

#include <QImage>
#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace failurespot {

class RolloutDataset;

// Decodes the frames of one trajectory on its own thread, nearest the playhead first, into a
// bounded cache the GUI reads without blocking. Some datasets decode AV1 at ~30 ms per random
// frame, so the GUI thread never calls RolloutDataset::frame() itself.
class FramePrefetcher : public QObject
{
    Q_OBJECT

public:
    explicit FramePrefetcher(QObject *parent = nullptr);
    ~FramePrefetcher() override;

    void setDataset(std::shared_ptr<const RolloutDataset> dataset);
    std::shared_ptr<const RolloutDataset> dataset() const;

    // Clears the cache; -1 means none. Emits trajectoryChanged.
    void setTrajectory(int index);
    int trajectory() const;
    int frameCount() const;

    void setPlayhead(int frame);
    int playhead() const;

    // Non-blocking lookups in the current trajectory.
    std::optional<QImage> frame(int frame) const;
    std::optional<QString> failure(int frame) const;

    static constexpr int cacheCapacity = 96;
    static constexpr int forwardFrames = 24;
    static constexpr int backwardFrames = 8;
    static constexpr int bigStep = 10;

Q_SIGNALS:
    void frameReady(int trajectory, int frame);
    void frameFailed(int trajectory, int frame, const QString &message);
    void trajectoryChanged(int trajectory);

private:
    void run();
    // Called with m_mutex held. -1 when everything wanted is cached or has failed.
    int nextWantedLocked() const;
    std::vector<int> wantedOrderLocked() const;
    void evictLocked();
    void resetLocked(int trajectory);
    void deliver(quint64 generation, int trajectory, int frame, const QString &error, bool failed);

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stop = false;
    std::shared_ptr<const RolloutDataset> m_dataset;
    int m_trajectory = -1;
    int m_frameCount = 0;
    int m_playhead = 0;
    // Bumped on every dataset or trajectory change, so results decoded for an earlier one are
    // recognised as stale both when they finish and when their queued delivery runs.
    std::atomic<quint64> m_generation{0};
    std::map<int, QImage> m_cache;
    std::map<int, QString> m_failures;
    std::thread m_thread;
};

} // namespace failurespot
