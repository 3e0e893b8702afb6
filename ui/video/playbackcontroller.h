#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace failurespot {

// The playhead clock, in frame indices. Playing advances by elapsed wall time x fps x speed
// rather than one frame per tick, so a slow paint or a busy event loop does not slow playback.
class PlaybackController : public QObject
{
    Q_OBJECT

public:
    explicit PlaybackController(QObject *parent = nullptr);

    // Clamps the playhead into the new range (and pauses when fewer than two frames remain).
    void setFrameCount(int n);
    int frameCount() const { return m_frameCount; }
    int frame() const { return m_frame; }

    void seek(int frame);
    void step(int delta);
    void home();
    void end();

    void play();
    void pause();
    void togglePlay();
    bool isPlaying() const { return m_timer.isActive(); }

    void setSpeed(double speed);
    double speed() const { return m_speed; }
    void faster();
    void slower();

    void setFramesPerSecond(double fps);
    double framesPerSecond() const { return m_fps; }

    static constexpr double minSpeed = 0.25;
    static constexpr double maxSpeed = 4.0;
    static constexpr double speedPresets[] = {0.25, 0.5, 1.0, 2.0, 4.0};

Q_SIGNALS:
    void frameChanged(int frame);
    void frameCountChanged(int frameCount);
    void playingChanged(bool playing);
    void speedChanged(double speed);

private:
    void tick();
    void updateInterval();

    QTimer m_timer;
    QElapsedTimer m_clock;
    int m_frameCount = 0;
    int m_frame = 0;
    double m_speed = 1.0;
    double m_fps = 20.0;
    double m_pending = 0.0; // fraction of a frame owed by the clock since the last advance
};

} // namespace failurespot
