#include "playbackcontroller.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

PlaybackController::PlaybackController(QObject *parent)
    : QObject(parent)
{
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &PlaybackController::tick);
    updateInterval();
}

void PlaybackController::setFrameCount(int n)
{
    n = std::max(0, n);
    if (n != m_frameCount) {
        m_frameCount = n;
        Q_EMIT frameCountChanged(n);
    }
    if (m_frameCount < 2)
        pause();
    seek(m_frame);
}

void PlaybackController::seek(int frame)
{
    const int clamped = std::clamp(frame, 0, std::max(0, m_frameCount - 1));
    if (clamped == m_frame)
        return;
    m_frame = clamped;
    Q_EMIT frameChanged(m_frame);
}

void PlaybackController::step(int delta)
{
    seek(m_frame + delta);
}

void PlaybackController::home()
{
    seek(0);
}

void PlaybackController::end()
{
    seek(m_frameCount - 1);
}

void PlaybackController::play()
{
    if (isPlaying() || m_frameCount < 2)
        return;
    if (m_frame >= m_frameCount - 1)
        seek(0);
    m_pending = 0.0;
    m_clock.start();
    m_timer.start();
    Q_EMIT playingChanged(true);
}

void PlaybackController::pause()
{
    if (!isPlaying())
        return;
    m_timer.stop();
    Q_EMIT playingChanged(false);
}

void PlaybackController::togglePlay()
{
    if (isPlaying())
        pause();
    else
        play();
}

void PlaybackController::setSpeed(double speed)
{
    if (!std::isfinite(speed))
        return;
    speed = std::clamp(speed, minSpeed, maxSpeed);
    if (speed == m_speed)
        return;
    m_speed = speed;
    updateInterval();
    Q_EMIT speedChanged(m_speed);
}

void PlaybackController::faster()
{
    for (double preset : speedPresets) {
        if (preset > m_speed) {
            setSpeed(preset);
            return;
        }
    }
}

void PlaybackController::slower()
{
    for (auto it = std::rbegin(speedPresets); it != std::rend(speedPresets); ++it) {
        if (*it < m_speed) {
            setSpeed(*it);
            return;
        }
    }
}

void PlaybackController::setFramesPerSecond(double fps)
{
    if (!std::isfinite(fps) || fps <= 0.0)
        return;
    m_fps = std::clamp(fps, 1.0, 1000.0);
    updateInterval();
}

void PlaybackController::updateInterval()
{
    // Ticking at twice the frame rate keeps the jitter below half a frame; the wall clock,
    // not the tick count, decides how far to advance.
    const double msPerFrame = 1000.0 / (m_fps * m_speed);
    m_timer.setInterval(std::clamp(int(msPerFrame / 2.0), 4, 50));
}

void PlaybackController::tick()
{
    m_pending += double(m_clock.restart()) / 1000.0 * m_fps * m_speed;
    const int advance = int(std::floor(m_pending));
    if (advance <= 0)
        return;
    m_pending -= advance;
    const int last = m_frameCount - 1;
    seek(std::min(last, m_frame + advance));
    if (m_frame >= last)
        pause();
}

} // namespace failurespot
