#include "fakedataset.h"
#include "frameimage.h"
#include "frameprefetcher.h"
#include "playbackcontroller.h"
#include "videopanel.h"
#include "frameview.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include <memory>

using namespace failurespot;

namespace {

std::shared_ptr<const RolloutDataset> simulate(const QTemporaryDir &dir, const QString &name, int frameSize,
                                               std::vector<SimCamera> cameras = {SimCamera::AgentView})
{
    const QString path = dir.filePath(name);
    SimulationOptions o;
    o.tasks = 1;
    o.rolloutsPerTask = 2;
    o.featureDim = 8;
    o.frameSize = frameSize;
    o.cameras = std::move(cameras);
    RolloutSimulator(o).write(path);
    return std::shared_ptr<const RolloutDataset>(openRolloutDataset(path));
}

// What the integrator does: one prefetcher, one controller, the panel shown in a window.
struct Rig
{
    explicit Rig(std::shared_ptr<const RolloutDataset> dataset, bool show = true)
        : panel(&playback, &frames)
    {
        frames.setDataset(std::move(dataset));
        frames.setTrajectory(0);
        playback.setFrameCount(frames.frameCount());
        panel.resize(640, 480);
        if (show)
            panel.show();
    }

    template<typename T>
    T *child(const char *name)
    {
        return panel.findChild<T *>(QLatin1String(name));
    }

    PlaybackController playback;
    FramePrefetcher frames;
    VideoPanel panel;
};

} // namespace

class TestVideoPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::shared_ptr<const RolloutDataset> m_withFrames;
    std::shared_ptr<const RolloutDataset> m_withoutFrames;
    std::shared_ptr<const RolloutDataset> m_twoCameras;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_withFrames = simulate(m_dir, QStringLiteral("frames.h5"), 64);
        m_withoutFrames = simulate(m_dir, QStringLiteral("noframes.h5"), 0);
        m_twoCameras = simulate(m_dir, QStringLiteral("cameras.h5"), 48, {SimCamera::AgentView, SimCamera::Wrist});
        QCOMPARE(m_twoCameras->cameraCount(0), 2);
        QVERIFY(m_withFrames->frameCount(0) > 40);
        QCOMPARE(m_withoutFrames->frameCount(0), 0);
    }

    void showsTheFrameAfterSeek_data()
    {
        QTest::addColumn<int>("frame");
        QTest::newRow("first") << 0;
        QTest::newRow("middle") << 23;
        QTest::newRow("far away") << 40;
    }

    void showsTheFrameAfterSeek()
    {
        QFETCH(int, frame);
        Rig rig(m_withFrames, false);
        QSignalSpy painted(&rig.panel, &VideoPanel::framePainted);
        rig.panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.panel));
        rig.playback.seek(frame);
        QTRY_COMPARE(rig.panel.displayedFrame(), frame);
        QTRY_VERIFY(painted.contains(QList<QVariant>{frame}));
        QVERIFY(rig.panel.overlayText().isEmpty());
        const QString status = rig.child<QLabel>("statusLabel")->text();
        QVERIFY2(status.startsWith(QStringLiteral("frame %1 / %2").arg(frame).arg(rig.frames.frameCount())),
                 qPrintable(status));
    }

    void oneCameraShowsNoSmallViews()
    {
        Rig rig(m_withFrames);
        QCOMPARE(rig.panel.visibleViewCount(), 1);
        QVERIFY(!rig.child<FrameView>("cameraView1")->isVisible());
        QVERIFY(rig.panel.view(0)->caption().isEmpty());
    }

    void everyCameraShowsThePlayheadFrame()
    {
        Rig rig(m_twoCameras);
        QCOMPARE(rig.panel.visibleViewCount(), 2);
        QVERIFY(rig.child<FrameView>("cameraView1")->isVisible());
        QVERIFY(!rig.child<FrameView>("cameraView2")->isVisible());
        QCOMPARE(rig.panel.view(0)->caption(), QStringLiteral("agentview"));
        QCOMPARE(rig.panel.view(1)->caption(), QStringLiteral("wrist"));
        rig.playback.seek(17);
        for (int slot = 0; slot < 2; ++slot) {
            QTRY_COMPARE(rig.panel.view(slot)->displayedFrame(), 17);
            QCOMPARE(rig.panel.view(slot)->image(), frameImage(m_twoCameras->frame(0, slot, 17)));
        }
        QVERIFY(rig.panel.view(0)->image() != rig.panel.view(1)->image());
    }

    void switchingMakesTheOtherCameraLarge_data()
    {
        QTest::addColumn<bool>("click");
        QTest::newRow("next camera (the C key's command)") << false;
        QTest::newRow("click the small view") << true;
    }

    void switchingMakesTheOtherCameraLarge()
    {
        QFETCH(bool, click);
        Rig rig(m_twoCameras);
        QVERIFY(QTest::qWaitForWindowExposed(&rig.panel));
        rig.playback.seek(9);
        QTRY_COMPARE(rig.panel.view(1)->displayedFrame(), 9);
        if (click)
            QTest::mouseClick(rig.panel.view(1), Qt::LeftButton);
        else
            rig.frames.nextCamera();
        QCOMPARE(rig.frames.primaryCamera(), 1);
        QCOMPARE(rig.panel.view(0)->caption(), QStringLiteral("wrist"));
        QCOMPARE(rig.panel.view(1)->caption(), QStringLiteral("agentview"));
        QTRY_COMPARE(rig.panel.view(0)->image(), frameImage(m_twoCameras->frame(0, 1, 9)));
        QTRY_COMPARE(rig.panel.view(1)->image(), frameImage(m_twoCameras->frame(0, 0, 9)));
    }

    void buttonsAndFrameSpinMoveThePlayhead()
    {
        Rig rig(m_withFrames);
        rig.child<QToolButton>("stepForward10")->click();
        QCOMPARE(rig.playback.frame(), 10);
        rig.child<QToolButton>("stepBack1")->click();
        QCOMPARE(rig.playback.frame(), 9);
        rig.child<QToolButton>("stepForward1")->click();
        rig.child<QToolButton>("stepForward1")->click();
        QCOMPARE(rig.playback.frame(), 11);
        rig.child<QToolButton>("stepBack10")->click();
        QCOMPARE(rig.playback.frame(), 1);
        QTRY_COMPARE(rig.panel.displayedFrame(), 1);

        auto *spin = rig.child<QSpinBox>("frameSpin");
        QCOMPARE(spin->value(), 1);
        spin->setValue(33);
        QCOMPARE(rig.playback.frame(), 33);
        QTRY_COMPARE(rig.panel.displayedFrame(), 33);

        rig.child<QToolButton>("playButton")->click();
        QVERIFY(rig.playback.isPlaying());
        QCOMPARE(rig.child<QToolButton>("playButton")->toolTip(), QStringLiteral("Pause"));
        rig.child<QToolButton>("playButton")->click();
        QVERIFY(!rig.playback.isPlaying());
    }

    void timestampJumpUsesTheMapping()
    {
        Rig rig(m_withFrames);
        // Five env steps per policy query.
        const int timestamps = (rig.playback.frameCount() + 4) / 5;
        rig.panel.setTimestampMapping([](int f) { return f / 5; }, [](int t) { return t * 5; }, timestamps);
        auto *spin = rig.child<QSpinBox>("timestampSpin");
        QCOMPARE(spin->maximum(), timestamps - 1);
        spin->setValue(4);
        QCOMPARE(rig.playback.frame(), 20);
        QTRY_COMPARE(rig.panel.displayedFrame(), 20);
        rig.playback.seek(27);
        QCOMPARE(spin->value(), 5);
        QCOMPARE(rig.child<QSpinBox>("frameSpin")->value(), 27);
        const QString status = rig.child<QLabel>("statusLabel")->text();
        QVERIFY2(status.endsWith(QStringLiteral("t 5 / %1").arg(timestamps)), qPrintable(status));
    }

    void placeholderWhenTheTrajectoryHasNoFrames()
    {
        Rig rig(m_withoutFrames);
        QCOMPARE(rig.frames.frameCount(), 0);
        // No trajectory of this file has video, so the panel says the file has none.
        QCOMPARE(rig.panel.overlayText(), QStringLiteral("No video in this file"));
        QCOMPARE(rig.panel.displayedFrame(), -1);
        // The integrator can still drive the playhead over the trajectory's steps.
        rig.playback.setFrameCount(m_withoutFrames->trajectory(0).numSamples);
        rig.child<QToolButton>("stepForward10")->click();
        QCOMPARE(rig.playback.frame(), 10);
        QCOMPARE(rig.child<QSpinBox>("frameSpin")->value(), 10);
        QCOMPARE(rig.panel.overlayText(), QStringLiteral("No video in this file"));
    }

    // A dataset with video whose trajectory lacks its file (a LeRobot episode without its mp4):
    // the placeholder names the missing file the reader reports.
    void placeholderNamesTheMissingVideoFile()
    {
        class MissingVideo : public FakeDataset
        {
        public:
            MissingVideo() : FakeDataset(1, 0)
            {
                m_info.cameraNames << QStringLiteral("top");
                m_trajectories[0].missingCameras << QStringLiteral("camera top: the video file /data/episode_000000.mp4 is missing");
            }
        };
        Rig rig(std::make_shared<const MissingVideo>());
        QCOMPARE(rig.frames.frameCount(), 0);
        QCOMPARE(rig.panel.overlayText(),
                 QStringLiteral("This trajectory has no frames: camera top: the video file /data/episode_000000.mp4 is missing"));
    }

    void placeholderShrinksToAStripWhenAsked()
    {
        Rig rig(m_withoutFrames);
        const int full = rig.panel.view(0)->height();
        rig.panel.setStripWhenNoFrames(true);
        QVERIFY(rig.panel.isStrip());
        // Still says why there is no picture, in two lines' height, transport included.
        QCOMPARE(rig.panel.overlayText(), QStringLiteral("No video in this file"));
        QTRY_VERIFY(rig.panel.view(0)->height() < full / 3);
        QVERIFY(rig.panel.view(0)->height() >= 2 * rig.panel.fontMetrics().height());
        QVERIFY(rig.panel.maximumHeight() < 200);
        QVERIFY(rig.child<QToolButton>("playButton")->isVisible());
        rig.panel.setStripWhenNoFrames(false);
        QVERIFY(!rig.panel.isStrip());
        QCOMPARE(rig.panel.maximumHeight(), QWIDGETSIZE_MAX);
        // With frames the option changes nothing.
        Rig withFrames(m_withFrames);
        withFrames.panel.setStripWhenNoFrames(true);
        QVERIFY(!withFrames.panel.isStrip());
        QCOMPARE(withFrames.panel.maximumHeight(), QWIDGETSIZE_MAX);
    }

    void keepsThePreviousImageUntilTheNewOneIsDecoded()
    {
        auto fake = std::make_shared<FakeDataset>(1, 100);
        Rig rig(fake);
        QTRY_COMPARE(rig.panel.displayedFrame(), 0);
        fake->hold = true;
        rig.playback.seek(60); // outside the prefetch window around 0
        QCOMPARE(rig.panel.displayedFrame(), 0);
        QVERIFY(rig.panel.overlayText().isEmpty());
        fake->hold = false;
        QTRY_COMPARE(rig.panel.displayedFrame(), 60);
    }

    void decodingErrorShowsOverTheFrame()
    {
        auto fake = std::make_shared<FakeDataset>(1, 100);
        fake->failFrame = 12;
        Rig rig(fake);
        rig.playback.seek(12);
        QTRY_VERIFY(rig.panel.overlayText().startsWith(QStringLiteral("frame 12 could not be decoded: ")));
        QVERIFY(rig.panel.overlayText().contains(QStringLiteral("corrupt frame 12")));
        rig.playback.step(1);
        QTRY_COMPARE(rig.panel.displayedFrame(), 13);
        QVERIFY(rig.panel.overlayText().isEmpty());
        // Coming back shows the same error without a new decode.
        rig.playback.step(-1);
        QVERIFY(rig.panel.overlayText().contains(QStringLiteral("corrupt frame 12")));
    }

    void switchingTrajectoryClearsTheOldImage()
    {
        auto fake = std::make_shared<FakeDataset>(2, 100);
        Rig rig(fake);
        rig.playback.seek(5);
        QTRY_COMPARE(rig.panel.displayedFrame(), 5);
        fake->hold = true;
        rig.frames.setTrajectory(1);
        QCOMPARE(rig.panel.displayedFrame(), -1);
        fake->hold = false;
        QTRY_COMPARE(rig.panel.displayedFrame(), 5);
    }
};

QTEST_MAIN(TestVideoPanel)
#include "tst_videopanel.moc"
