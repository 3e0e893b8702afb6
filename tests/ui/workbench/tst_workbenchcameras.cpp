#include "workbenchtestdata.h"

#include "frameprefetcher.h"
#include "frameview.h"
#include "videopanel.h"

#include <QtTest>

using namespace failurespot;
using namespace failurespot::testing;

namespace {

QString simulateCameras(const QTemporaryDir &dir, const QString &name, std::vector<SimCamera> cameras)
{
    SimulationOptions o;
    o.tasks = 1;
    o.rolloutsPerTask = 6;
    o.featureDim = 16;
    o.frameSize = 32;
    o.threads = 0;
    o.cameras = std::move(cameras);
    const QString path = dir.filePath(name);
    RolloutSimulator(o).write(path);
    return path;
}

} // namespace

// The camera key in the real window: C makes the next camera large, and the choice comes back
// when the same dataset is opened again, but not for another dataset.
class TestWorkbenchCameras : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_twoCameras;
    QString m_otherTwoCameras;

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("tst_workbenchcameras"));
        QVERIFY(m_dir.isValid());
        m_twoCameras = simulateCameras(m_dir, QStringLiteral("two.h5"), {SimCamera::AgentView, SimCamera::Wrist});
        m_otherTwoCameras = simulateCameras(m_dir, QStringLiteral("other.h5"), {SimCamera::AgentView, SimCamera::Wrist});
    }

    void cameraKeySwitchesAndIsRememberedPerDataset()
    {
        {
            WorkbenchWindow window;
            showActive(window);
            QVERIFY(openAndWait(window, m_twoCameras, m_dir.filePath(QStringLiteral("two.db"))));
            FramePrefetcher *frames = window.controller()->frames();
            VideoPanel *video = window.videoPanel();
            QCOMPARE(frames->cameraNames(), QStringList({QStringLiteral("agentview"), QStringLiteral("wrist")}));
            QCOMPARE(video->visibleViewCount(), 2);
            QCOMPARE(video->view(0)->caption(), QStringLiteral("agentview"));
            press(window, Qt::Key_C);
            QCOMPARE(frames->primaryCamera(), 1);
            QCOMPARE(video->view(0)->caption(), QStringLiteral("wrist"));
            QCOMPARE(video->view(1)->caption(), QStringLiteral("agentview"));
            QCOMPARE(WorkbenchSettings::primaryCamera(m_twoCameras), QStringLiteral("wrist"));
            // The choice holds from one trajectory to the next.
            window.controller()->setCurrentTrajectory(3);
            QCOMPARE(frames->primaryCamera(), 1);
        }
        {
            WorkbenchWindow window;
            showActive(window);
            QVERIFY(openAndWait(window, m_twoCameras, m_dir.filePath(QStringLiteral("two.db"))));
            QCOMPARE(window.controller()->frames()->primaryCamera(), 1);
            QCOMPARE(window.videoPanel()->view(0)->caption(), QStringLiteral("wrist"));
        }
        {
            WorkbenchWindow window;
            showActive(window);
            QVERIFY(openAndWait(window, m_otherTwoCameras, m_dir.filePath(QStringLiteral("other.db"))));
            QCOMPARE(window.controller()->frames()->primaryCamera(), 0);
            QCOMPARE(window.videoPanel()->view(0)->caption(), QStringLiteral("agentview"));
        }
    }
};

QTEST_MAIN(TestWorkbenchCameras)
#include "tst_workbenchcameras.moc"
