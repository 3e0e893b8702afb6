#pragma once

#include <QWidget>

#include <functional>
#include <vector>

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
// With several cameras the primary one is shown large and up to three more beside it, all at
// the playhead's frame; clicking a small one (or FramePrefetcher::nextCamera) makes it large.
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

    // Slot 0 is the large view; slots 1.. the small ones (hidden when unused).
    int visibleViewCount() const;
    FrameView *view(int slot) const;
    int cameraOfSlot(int slot) const;

    // With `on`, a trajectory without frames shrinks the frame area to a strip that holds the
    // placeholder text, leaving the room to what the integrator shows instead (the features
    // view); off, the placeholder fills the panel.
    void setStripWhenNoFrames(bool on);
    bool isStrip() const { return m_strip; }

Q_SIGNALS:
    void framePainted(int frame);

private:
    void buildTransport(QWidget *bar);
    void showCurrentFrame();
    void showFrame(int slot, int frame);
    void showPlaceholder(const QString &text);
    void onFrameReady(int trajectory, int camera, int frame);
    void onTrajectoryChanged();
    void updateCameraViews();
    void updateFrameArea();
    void updateTransport();
    void updatePlayButton(bool playing);
    void updateSpeed(double speed);
    int timestampOf(int frame) const;
    int frameOf(int timestamp) const;
    int timestampCount() const;

    PlaybackController *m_playback;
    FramePrefetcher *m_frames;
    FrameView *m_view = nullptr;        // m_views[0]
    std::vector<FrameView *> m_views;
    QWidget *m_column = nullptr;        // holds the small views
    QToolButton *m_playButton = nullptr;
    QComboBox *m_speedCombo = nullptr;
    QSpinBox *m_frameSpin = nullptr;
    QSpinBox *m_timestampSpin = nullptr;
    QLabel *m_status = nullptr;
    QWidget *m_bar = nullptr;
    bool m_stripWhenNoFrames = false;
    bool m_strip = false;
    std::function<int(int)> m_timestampOfFrame;
    std::function<int(int)> m_frameOfTimestamp;
    int m_timestampCount = -1; // -1: identity mapping, as many timestamps as frames
};

} // namespace failurespot
