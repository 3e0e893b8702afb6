#include "workbenchtestdata.h"

#include "playbackcontroller.h"
#include "queuepanel.h"
#include "scorechartview.h"
#include "scorepanel.h"
#include "videopanel.h"

using namespace failurespot;
using namespace failurespot::testing;

// The score chart and the video share one time axis: a click at timestamp t shows the frame
// that timestamp was taken at, and the playhead follows the video.
class TestWorkbenchChart : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("chart"));
        m_path = simulate(m_dir, 1, 12);
    }

    void clickOnTheChartMovesTheVideo_data()
    {
        QTest::addColumn<double>("where"); // fraction of T
        QTest::newRow("start") << 0.0;
        QTest::newRow("early") << 0.1;
        QTest::newRow("middle") << 0.5;
        QTest::newRow("end") << 1.0;
    }
    void clickOnTheChartMovesTheVideo()
    {
        QFETCH(double, where);
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path));
        WorkbenchController *c = window.controller();
        const int T = c->timeAxis().timestampCount();
        const int t = int(std::lround(where * (T - 1)));
        const QPoint at = window.scorePanel()->viewPositionOf(t, 0.5);
        QTest::mouseClick(window.scorePanel()->chartView()->viewport(), Qt::LeftButton, {}, at);
        const int frame = c->timeAxis().frameOfTimestamp(t);
        QTRY_COMPARE(c->playback()->frame(), frame);
        QTRY_COMPARE(window.videoPanel()->displayedFrame(), frame);
        QCOMPARE(c->currentTimestamp(), t);
        QCOMPARE(window.scorePanel()->playhead(), double(t));
    }

    void labeledSegmentIsShadedWhenTheTrajectoryIsShown()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path, m_dir.filePath(QStringLiteral("segment.db"))));
        WorkbenchController *c = window.controller();
        WorkbenchSession *s = c->session();
        const int failed = firstInQueue(*s, false), other = firstInQueue(*s, true);
        QVERIFY(failed >= 0 && other >= 0);
        Annotation a;
        a.trajectory = s->dataset()->trajectory(failed).key;
        a.outcome = Outcome::Failure;
        a.tDev = 3;
        a.status = AnnotationStatus::Labeled;
        s->save(a);
        window.queuePanel()->selectTrajectory(other);
        window.queuePanel()->selectTrajectory(failed);
        const QList<QPointF> segment = window.scorePanel()->curvePoints(ScorePanel::Curve::Segment);
        QVERIFY(!segment.isEmpty());
        QCOMPARE(segment.first().x(), 3.0);
    }
};

QTEST_MAIN(TestWorkbenchChart)
#include "tst_workbenchchart.moc"
