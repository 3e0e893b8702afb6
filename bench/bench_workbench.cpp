// The workbench's interactive speed, offscreen: one frame step (key press to the new frame
// painted and the chart's playhead moved), opening a file to its first frame on screen, and
// redrawing the score panel for a 1,000-step trajectory. Usage:
//   QT_QPA_PLATFORM=offscreen bench_workbench ROLLOUTS.h5 WORKDIR [SHARED_DATA]
// With SHARED_DATA, frame steps are also timed on a real AV1 robot video (a one-trajectory
// rollout file that names the video), where a random frame costs ~30 ms to decode. Frame steps
// are also timed on a simulated two-camera file (agentview + wrist, written here), where a step
// is done when both views have painted the new frame.
#include "benchutil.h"

#include "data/rolloutwriter.h"
#include "data/videoframereader.h"
#include "sim/rolloutsimulator.h"

#include "frameprefetcher.h"
#include "frameview.h"
#include "playbackcontroller.h"
#include "scorechartview.h"
#include "scorepanel.h"
#include "videopanel.h"
#include "workbenchcontroller.h"
#include "workbenchsettings.h"
#include "workbenchwindow.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <random>

using namespace failurespot;

namespace {

// Runs the event loop until `done` holds (or 10 s pass).
template <typename Done>
bool spinUntil(Done done)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < 10000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    return done();
}

// One trajectory whose frames are an external video: T = N / 5 policy queries.
QString writeVideoRollout(const QDir &work, const QString &video)
{
    const int frames = VideoFrameReader(video).frameCount();
    DatasetInfo d;
    d.policy = QStringLiteral("bench");
    d.chunkSize = 5;
    d.execSteps = 5;
    d.actionDim = 7;
    d.featureDim = 16;
    TrajectoryInfo t;
    t.key = QStringLiteral("video_0");
    t.taskId = 0;
    t.task = QStringLiteral("real robot video");
    t.numSamples = frames;
    t.numTimestamps = frames / 5;
    t.success = true;
    t.hasSuccess = true;
    t.frameSource = FrameSource::ExternalVideo;
    t.frameLocation = work.relativeFilePath(video);
    TrajectoryData data;
    std::mt19937 rng(3);
    std::normal_distribution<float> n;
    data.features = RowMatrixXf::NullaryExpr(t.numTimestamps, 16, [&] { return n(rng); });
    data.chunks = RowMatrixXf::NullaryExpr(t.numTimestamps, 35, [&] { return n(rng); });
    data.actions = RowMatrixXf::NullaryExpr(frames, 7, [&] { return n(rng); });
    for (int k = 0; k < t.numTimestamps; ++k)
        data.envStep.push_back(5 * k);
    data.chunkSize = 5;
    data.actionDim = 7;
    const QString path = work.filePath(QStringLiteral("video-rollout.h5"));
    RolloutWriter writer(path, d);
    writer.writeTrajectory(t, data);
    writer.finish();
    return path;
}

// Median key-to-painted time of 200 steps on the window's current trajectory (50 forward,
// 50 back, ...), as an annotator scrubs. A step ends when every camera view on screen has
// painted the new frame and the chart's playhead has moved.
double medianStepMs(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    VideoPanel *video = window.videoPanel();
    std::vector<int> painted(size_t(video->visibleViewCount()), -1);
    std::vector<QMetaObject::Connection> watches;
    for (int slot = 0; slot < video->visibleViewCount(); ++slot)
        watches.push_back(QObject::connect(video->view(slot), &FrameView::framePainted, &window,
                                           [&painted, slot](int f) { painted[size_t(slot)] = f; }));
    video->setFocus();
    const int frames = c->playback()->frameCount();
    const double step = medianMs(200, [&](int r) {
        const bool back = (r / 50) % 2 == 1 || c->playback()->frame() + 1 >= frames;
        const int target = c->playback()->frame() + (back ? -1 : 1);
        QTest::keyClick(QApplication::focusWidget(), back ? Qt::Key_Left : Qt::Key_Right);
        const double expected = c->timeAxis().positionOfFrame(target);
        spinUntil([&] {
            return std::all_of(painted.begin(), painted.end(), [&](int f) { return f == target; })
                   && window.scorePanel()->playhead() == expected;
        });
    });
    for (const QMetaObject::Connection &watch : watches)
        QObject::disconnect(watch);
    return step;
}

// 50 pi0 rollouts (5 tasks x 10) with 128 px agentview and wrist frames.
QString writeTwoCameraRollouts(const QDir &work)
{
    SimulationOptions o;
    o.tasks = 5;
    o.rolloutsPerTask = 10;
    o.threads = 0;
    o.cameras = {SimCamera::AgentView, SimCamera::Wrist};
    const QString path = work.filePath(QStringLiteral("two-cameras.h5"));
    RolloutSimulator(o).write(path);
    return path;
}

void activate(WorkbenchWindow &window)
{
    window.resize(1500, 900);
    window.show();
    QApplication::setActiveWindow(&window);
    if (!QTest::qWaitForWindowActive(&window))
        std::fprintf(stderr, "bench_workbench: the window did not become active\n");
}

} // namespace

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_workbench ROLLOUTS.h5 WORKDIR\n");
        return 2;
    }
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FailureSpotBench"));
    QSettings().clear();
    WorkbenchSettings::autoRetrain().set(false);
    const QString rollouts = QString::fromLocal8Bit(argv[1]);
    QDir work(QString::fromLocal8Bit(argv[2]));
    work.removeRecursively();
    QDir().mkpath(work.path());

    // Open to first frame: a new window and a new label database each time.
    const double open = medianMs(5, [&](int r) {
        WorkbenchWindow window;
        activate(window);
        bool painted = false;
        QObject::connect(window.videoPanel(), &VideoPanel::framePainted, &window, [&] { painted = true; });
        window.openDataset(rollouts, work.filePath(QStringLiteral("open-%1.db").arg(r)));
        spinUntil([&] { return painted; });
    });
    printResult("workbench open 500 to first frame", open, "ms", "< 1000 ms");

    {
    WorkbenchWindow window;
    activate(window);
    window.openDataset(rollouts, work.filePath(QStringLiteral("steps.db")));
    spinUntil([&] { return window.isReady(); });
    const double step = medianStepMs(window);
    printResult("workbench frame step (key to painted)", step, "ms", "< 16 ms");
    } // the window (and its training thread) is gone before the chart is measured alone
    {
        WorkbenchWindow window;
        activate(window);
        window.openDataset(writeTwoCameraRollouts(work), work.filePath(QStringLiteral("two-cameras.db")));
        spinUntil([&] { return window.isReady(); });
        if (window.videoPanel()->visibleViewCount() != 2)
            std::fprintf(stderr, "bench_workbench: expected two camera views, found %d\n", window.videoPanel()->visibleViewCount());
        printResult("workbench frame step, two cameras (both painted)", medianStepMs(window), "ms", "< 16 ms");
    }
    if (argc > 3) {
        const QString video = QDir(QDir(QString::fromLocal8Bit(argv[3])).absolutePath()).filePath(QStringLiteral("robot-videos/unitree-g1/episode_000001.mp4"));
        WorkbenchWindow window;
        activate(window);
        window.openDataset(writeVideoRollout(work, video), work.filePath(QStringLiteral("video.db")));
        spinUntil([&] { return window.isReady(); });
        printResult("workbench frame step, AV1 video", medianStepMs(window), "ms", "< 16 ms");
    }

    // The score panel with a T = 1000 trajectory: curves replaced and repainted, and the
    // playhead moved and repainted (what playback does every frame).
    ScorePanel panel;
    panel.resize(1000, 380);
    panel.show();
    if (!QTest::qWaitForWindowExposed(&panel))
        std::fprintf(stderr, "bench_workbench: the score panel was not exposed\n");
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    TrajectoryCurves curves;
    curves.key = QStringLiteral("bench");
    curves.length = 1000;
    curves.scores.resize(1000);
    curves.band.resize(1000);
    curves.pseudoLabel.resize(1000);
    for (int t = 0; t < 1000; ++t) {
        curves.scores[t] = 0.5f * u(rng) + float(t) / 2000.0f;
        curves.band[t] = 0.7f;
        curves.pseudoLabel[t] = u(rng);
    }
    curves.detectedOnset = 600;
    const double redraw = medianMs(50, [&](int r) {
        curves.key = QStringLiteral("bench-%1").arg(r);
        panel.setCurves(curves);
        panel.setAnnotatedSegment(400, -1);
        panel.chartView()->viewport()->repaint();
    });
    printResult("score panel redraw T=1000", redraw, "ms", "< 10 ms");
    if (qEnvironmentVariableIsSet("FS_BENCH_DETAIL")) {
        printResult("  setCurves only", medianMs(50, [&](int r) { curves.key = QStringLiteral("b-%1").arg(r); panel.setCurves(curves); }), "ms", "-");
        printResult("  repaint only", medianMs(50, [&](int) { panel.chartView()->viewport()->repaint(); }), "ms", "-");
    }
    // Only the strip the playhead leaves and enters is repainted, as in the running window.
    const double playhead = medianMs(200, [&](int r) {
        panel.setPlayhead(double(r % 1000));
        for (int k = 0; k < 3; ++k)
            QCoreApplication::processEvents();
    });
    printResult("score panel playhead move T=1000", playhead, "ms", "< 10 ms");
    return 0;
}
