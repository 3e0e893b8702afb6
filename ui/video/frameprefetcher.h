#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include <array>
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
// With several cameras (at most maxCameras) every camera is decoded for the same frames in the
// same order, the primary camera (the one shown large) first at each frame, so the views stay
// in step. The primary camera follows a preferred name across trajectories.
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

    // Non-blocking lookups in the current trajectory; without a camera, camera 0.
    std::optional<QImage> frame(int frame) const { return this->frame(0, frame); }
    std::optional<QString> failure(int frame) const { return failure(0, frame); }
    std::optional<QImage> frame(int camera, int frame) const;
    std::optional<QString> failure(int camera, int frame) const;

    // The current trajectory's cameras that are decoded (at most maxCameras), default first.
    int cameraCount() const;
    QStringList cameraNames() const;
    // The camera decoded first at each frame. Setting it also makes its name the preferred one.
    int primaryCamera() const;
    void setPrimaryCamera(int camera);
    void nextCamera(); // the next camera becomes primary, wrapping
    // The camera made primary whenever a trajectory with a camera of this name is shown.
    void setPreferredCamera(const QString &name);
    QString preferredCamera() const;

    static constexpr int maxCameras = 4;
    static constexpr int cacheCapacity = 96; // frames per camera
    static constexpr int forwardFrames = 24;
    static constexpr int backwardFrames = 8;
    static constexpr int bigStep = 10;

Q_SIGNALS:
    // Camera 0 only, as before cameras existed; the camera signals report every camera.
    void frameReady(int trajectory, int frame);
    void frameFailed(int trajectory, int frame, const QString &message);
    void cameraFrameReady(int trajectory, int camera, int frame);
    void cameraFrameFailed(int trajectory, int camera, int frame, const QString &message);
    void trajectoryChanged(int trajectory);
    void primaryCameraChanged(int camera, const QString &name);

private:
    void run();
    struct Wanted
    {
        int camera = -1;
        int frame = -1;
    };
    // Called with m_mutex held. camera -1 when everything wanted is cached or has failed.
    Wanted nextWantedLocked() const;
    std::vector<int> wantedOrderLocked() const;
    void evictLocked(int camera);
    void resetLocked(int trajectory);
    void deliver(quint64 generation, int trajectory, int camera, int frame, const QString &error, bool failed);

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
    int m_cameraCount = 0;
    int m_primary = 0;
    QStringList m_cameraNames;
    QString m_preferred;
    std::array<std::map<int, QImage>, maxCameras> m_cache;    // per camera: frame -> image
    std::array<std::map<int, QString>, maxCameras> m_failures;
    std::thread m_thread;
};

} // namespace failurespot
