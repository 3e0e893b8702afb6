#pragma once

#include <QWidget>

#include <functional>

class QComboBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace failurespot {

class FramePrefetcher;
class FrameView;
class PlaybackController;

// The current frame and a transport bar. The panel follows the controller's playhead, asks the
// prefetcher for that frame and paints it when it is decoded; it never waits for a decode.
// The integrator owns both objects: it sets the prefetcher's trajectory and the controller's
// frame count; the panel creates no shortcuts (the action registry does).
class VideoPanel : public QWidget
{
    Q_OBJECT

public:
    VideoPanel(PlaybackController *playback, FramePrefetcher *frames, QWidget *parent = nullptr);

    // Frames are env steps, timestamps are policy queries; identity until set.
    void setTimestampMapping(std::function<int(int frame)> timestampOfFrame,
                             std::function<int(int timestamp)> frameOfTimestamp, int timestampCount);

    // The frame whose image is shown (-1 none), and the text over the frame area (placeholder
    // or decoding error; empty when none).
    int displayedFrame() const;
    QString overlayText() const;

Q_SIGNALS:
    void framePainted(int frame);

private:
    void buildTransport(QWidget *bar);
    void showCurrentFrame();
    void onFrameReady(int trajectory, int frame);
    void onFrameFailed(int trajectory, int frame, const QString &message);
    void onTrajectoryChanged();
    void updateTransport();
    void updatePlayButton(bool playing);
    void updateSpeed(double speed);
    int timestampOf(int frame) const;
    int frameOf(int timestamp) const;
    int timestampCount() const;

    PlaybackController *m_playback;
    FramePrefetcher *m_frames;
    FrameView *m_view = nullptr;
    QToolButton *m_playButton = nullptr;
    QComboBox *m_speedCombo = nullptr;
    QSpinBox *m_frameSpin = nullptr;
    QSpinBox *m_timestampSpin = nullptr;
    QLabel *m_status = nullptr;
    std::function<int(int)> m_timestampOfFrame;
    std::function<int(int)> m_frameOfTimestamp;
    int m_timestampCount = -1; // -1: identity mapping, as many timestamps as frames
};

} // namespace failurespot
