#include "frameprefetcher.h"

#include "data/dataerror.h"
#include "data/rolloutdataset.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdlib>
#include <exception>

namespace failurespot {

namespace {

// The QImage is a deep copy: the cv::Mat (and the dataset's own cache entry) may be freed
// while the image is still on screen.
QImage toImage(const cv::Mat &mat, QString *error)
{
    if (mat.empty()) {
        *error = QStringLiteral("the decoder returned an empty image");
        return {};
    }
    if (mat.type() != CV_8UC3) {
        *error = QStringLiteral("unsupported pixel format (expected 8-bit RGB)");
        return {};
    }
    const QImage view(mat.data, mat.cols, mat.rows, int(mat.step), QImage::Format_RGB888);
    return view.copy();
}

} // namespace

FramePrefetcher::FramePrefetcher(QObject *parent)
    : QObject(parent)
{
    m_thread = std::thread(&FramePrefetcher::run, this);
}

FramePrefetcher::~FramePrefetcher()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    m_thread.join();
}

void FramePrefetcher::setDataset(std::shared_ptr<const RolloutDataset> dataset)
{
    {
        std::lock_guard lock(m_mutex);
        m_dataset = std::move(dataset);
        resetLocked(-1);
    }
    m_wake.notify_all();
    Q_EMIT trajectoryChanged(-1);
}

std::shared_ptr<const RolloutDataset> FramePrefetcher::dataset() const
{
    std::lock_guard lock(m_mutex);
    return m_dataset;
}

void FramePrefetcher::setTrajectory(int index)
{
    int count = 0;
    QStringList names;
    std::shared_ptr<const RolloutDataset> dataset = this->dataset();
    if (!dataset || index < 0 || index >= dataset->size()) {
        index = -1;
    } else {
        // Reading the count may open the trajectory's video; a broken one simply has no frames
        // here, and the panel shows its placeholder. Every camera shares camera 0's count.
        try {
            count = std::max(0, dataset->frameCount(index));
            names = dataset->cameraNames(index).mid(0, maxCameras);
        } catch (const std::exception &) {
            count = 0;
        }
    }
    int primary = 0;
    QString name;
    {
        std::lock_guard lock(m_mutex);
        resetLocked(index);
        m_frameCount = count;
        m_cameraNames = count > 0 ? names : QStringList();
        m_cameraCount = int(m_cameraNames.size());
        m_primary = std::max(0, int(m_cameraNames.indexOf(m_preferred)));
        primary = m_primary;
        name = m_cameraNames.value(primary);
    }
    m_wake.notify_all();
    Q_EMIT trajectoryChanged(index);
    Q_EMIT primaryCameraChanged(primary, name);
}

int FramePrefetcher::cameraCount() const
{
    std::lock_guard lock(m_mutex);
    return m_cameraCount;
}

QStringList FramePrefetcher::cameraNames() const
{
    std::lock_guard lock(m_mutex);
    return m_cameraNames;
}

int FramePrefetcher::primaryCamera() const
{
    std::lock_guard lock(m_mutex);
    return m_primary;
}

void FramePrefetcher::setPrimaryCamera(int camera)
{
    QString name;
    {
        std::lock_guard lock(m_mutex);
        if (camera < 0 || camera >= m_cameraCount || camera == m_primary)
            return;
        m_primary = camera;
        m_preferred = name = m_cameraNames.value(camera);
    }
    m_wake.notify_all();
    Q_EMIT primaryCameraChanged(camera, name);
}

void FramePrefetcher::nextCamera()
{
    int next = 0;
    {
        std::lock_guard lock(m_mutex);
        if (m_cameraCount < 2)
            return;
        next = (m_primary + 1) % m_cameraCount;
    }
    setPrimaryCamera(next);
}

void FramePrefetcher::setPreferredCamera(const QString &name)
{
    int primary = -1;
    {
        std::lock_guard lock(m_mutex);
        m_preferred = name;
        const int index = int(m_cameraNames.indexOf(name));
        if (index >= 0 && index != m_primary)
            primary = m_primary = index;
    }
    if (primary >= 0) {
        m_wake.notify_all();
        Q_EMIT primaryCameraChanged(primary, name);
    }
}

QString FramePrefetcher::preferredCamera() const
{
    std::lock_guard lock(m_mutex);
    return m_preferred;
}

void FramePrefetcher::resetLocked(int trajectory)
{
    ++m_generation;
    m_trajectory = trajectory;
    m_frameCount = 0;
    m_playhead = 0;
    m_cameraCount = 0;
    m_cameraNames.clear();
    m_primary = 0;
    for (auto &cache : m_cache)
        cache.clear();
    for (auto &failures : m_failures)
        failures.clear();
}

int FramePrefetcher::trajectory() const
{
    std::lock_guard lock(m_mutex);
    return m_trajectory;
}

int FramePrefetcher::frameCount() const
{
    std::lock_guard lock(m_mutex);
    return m_frameCount;
}

void FramePrefetcher::setPlayhead(int frame)
{
    {
        std::lock_guard lock(m_mutex);
        const int clamped = std::clamp(frame, 0, std::max(0, m_frameCount - 1));
        if (clamped == m_playhead)
            return;
        m_playhead = clamped;
    }
    m_wake.notify_all();
}

int FramePrefetcher::playhead() const
{
    std::lock_guard lock(m_mutex);
    return m_playhead;
}

std::optional<QImage> FramePrefetcher::frame(int camera, int frame) const
{
    std::lock_guard lock(m_mutex);
    if (camera < 0 || camera >= maxCameras)
        return std::nullopt;
    const auto it = m_cache[size_t(camera)].find(frame);
    if (it == m_cache[size_t(camera)].end())
        return std::nullopt;
    return it->second;
}

std::optional<QString> FramePrefetcher::failure(int camera, int frame) const
{
    std::lock_guard lock(m_mutex);
    if (camera < 0 || camera >= maxCameras)
        return std::nullopt;
    const auto it = m_failures[size_t(camera)].find(frame);
    if (it == m_failures[size_t(camera)].end())
        return std::nullopt;
    return it->second;
}

std::vector<int> FramePrefetcher::wantedOrderLocked() const
{
    // Single steps and the +-10 jumps come right after the playhead because they are what the
    // annotator presses next; then the playback direction, then a little history.
    const int p = m_playhead;
    std::vector<int> order{p, p + 1, p - 1, p + bigStep, p - bigStep};
    for (int d = 2; d <= forwardFrames; ++d)
        order.push_back(p + d);
    for (int d = 2; d <= backwardFrames; ++d)
        order.push_back(p - d);
    return order;
}

FramePrefetcher::Wanted FramePrefetcher::nextWantedLocked() const
{
    if (!m_dataset || m_trajectory < 0)
        return {};
    for (int f : wantedOrderLocked()) {
        if (f < 0 || f >= m_frameCount)
            continue;
        // The large view's frame first, then the same frame of the others.
        for (int k = 0; k < m_cameraCount; ++k) {
            const int camera = (m_primary + k) % m_cameraCount;
            const size_t c = size_t(camera);
            if (m_cache[c].count(f) == 0 && m_failures[c].count(f) == 0)
                return {camera, f};
        }
    }
    return {};
}

void FramePrefetcher::evictLocked(int camera)
{
    std::map<int, QImage> &cache = m_cache[size_t(camera)];
    while (int(cache.size()) > cacheCapacity) {
        auto farthest = cache.begin();
        for (auto it = cache.begin(); it != cache.end(); ++it) {
            if (std::abs(it->first - m_playhead) > std::abs(farthest->first - m_playhead))
                farthest = it;
        }
        cache.erase(farthest);
    }
}

void FramePrefetcher::run()
{
    std::unique_lock lock(m_mutex);
    for (;;) {
        Wanted next;
        m_wake.wait(lock, [&] { return m_stop || (next = nextWantedLocked()).camera >= 0; });
        if (m_stop)
            return;

        const quint64 generation = m_generation;
        const int trajectory = m_trajectory;
        const std::shared_ptr<const RolloutDataset> dataset = m_dataset;
        const int camera = next.camera, wanted = next.frame;
        lock.unlock();

        QImage image;
        QString error;
        try {
            image = toImage(dataset->frame(trajectory, camera, wanted), &error);
        } catch (const DataError &e) {
            error = e.text();
        } catch (const std::exception &e) {
            error = QString::fromUtf8(e.what());
        }
        const bool failed = image.isNull();
        if (failed && error.isEmpty())
            error = QStringLiteral("unknown error");

        lock.lock();
        if (generation != m_generation)
            continue;
        if (failed) {
            m_failures[size_t(camera)][wanted] = error;
        } else {
            m_cache[size_t(camera)][wanted] = image;
            evictLocked(camera);
        }
        lock.unlock();
        // Queued to this object: if it is destroyed first, Qt discards the pending call.
        QMetaObject::invokeMethod(
            this, [this, generation, trajectory, camera, wanted, error, failed] {
                deliver(generation, trajectory, camera, wanted, error, failed);
            },
            Qt::QueuedConnection);
        lock.lock();
    }
}

void FramePrefetcher::deliver(quint64 generation, int trajectory, int camera, int frame,
                              const QString &error, bool failed)
{
    if (generation != m_generation)
        return;
    if (failed) {
        Q_EMIT cameraFrameFailed(trajectory, camera, frame, error);
        if (camera == 0)
            Q_EMIT frameFailed(trajectory, frame, error);
    } else {
        Q_EMIT cameraFrameReady(trajectory, camera, frame);
        if (camera == 0)
            Q_EMIT frameReady(trajectory, frame);
    }
}

} // namespace failurespot
