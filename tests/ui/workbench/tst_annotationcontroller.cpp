#include "workbenchtestdata.h"

#include "annotationcontroller.h"
#include "playbackcontroller.h"

#include "data/rolloutdataset.h"
#include "store/labelstore.h"

#include <QList>

#include <memory>
#include <set>

using namespace failurespot;
using namespace failurespot::testing;

// What a label records of its cost: the distinct timesteps the annotator had on screen while
// the trajectory was open (the playhead's positions, as WorkbenchController::playheadMoved
// reports them), stored with the label next to the seconds spent.
class TestAnnotationController : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    FreshSessions m_sessions{m_dir, QStringLiteral("labels")};

    std::unique_ptr<WorkbenchSession> newSession() { return m_sessions.open(m_path); }

    static std::optional<Annotation> stored(const WorkbenchSession &session, int index)
    {
        return LabelStore(session.databasePath()).find(session.fingerprint(), session.dataset()->trajectory(index).key, QStringLiteral("tester"));
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("annotationcontroller"));
        m_path = simulate(m_dir, 2, 8);
    }

    void countsDistinctTimestepsWatched_data()
    {
        QTest::addColumn<QList<double>>("positions");
        QTest::addColumn<int>("distinct");
        QTest::newRow("each timestep once") << QList<double>{0, 1, 2, 3, 4} << 5;
        QTest::newRow("repeats count once") << QList<double>{0, 1, 2, 1, 0, 1, 2, 7, 7, 3} << 5;
        // A video shows several frames per policy query: each is the timestep it belongs to.
        QTest::newRow("video frames between queries") << QList<double>{0, 0.25, 0.5, 0.75, 1, 1.5, 4.9, 4} << 3;
        QTest::newRow("a jump back and forth") << QList<double>{0, 9, 0, 9, 5} << 3;
        QTest::newRow("outside the trajectory is ignored") << QList<double>{-1, 2, 1e9, 2} << 1;
    }

    // Show a trajectory, move the playhead, label it: the stored count is the distinct count.
    void countsDistinctTimestepsWatched()
    {
        QFETCH(QList<double>, positions);
        QFETCH(int, distinct);
        auto session = newSession();
        const int index = firstInQueue(*session, true);
        QVERIFY(index >= 0);
        QVERIFY(session->dataset()->trajectory(index).numTimestamps > 10);
        AnnotationController controller(session.get());
        controller.setTrajectory(index, -1);
        QCOMPARE(controller.timestepsWatched(), 0);
        for (double p : positions)
            controller.notePlayhead(p);
        QCOMPARE(controller.timestepsWatched(), distinct);
        controller.setOutcome(Outcome::CleanSuccess);
        const std::optional<Annotation> label = stored(*session, index);
        QVERIFY(label);
        QCOMPARE(label->status, AnnotationStatus::Labeled);
        QCOMPARE(label->timestepsWatched, distinct);
        QVERIFY(label->secondsSpent > 0.0);
    }

    // Through the workbench's playhead: its first frame, seeks to timesteps, video frames
    // stepped one by one. The expected count comes from the time axis, not from the controller.
    // The connection is the workbench's (WorkbenchController::open); made here as well, it is
    // harmless, since a timestep counts once however often it is reported.
    void countsThroughThePlayhead()
    {
        WorkbenchController c;
        QVERIFY(c.open(m_path, m_dir.filePath(QStringLiteral("playhead.db"))));
        connect(&c, &WorkbenchController::playheadMoved, c.annotation(), &AnnotationController::notePlayhead);
        const int index = firstInQueue(*c.session(), true);
        QVERIFY(index >= 0);
        c.setCurrentTrajectory(index);
        std::set<int> seen{c.currentTimestamp()};
        for (int t : {3, 5, 3, 8, 5}) {
            c.seekTimestamp(t);
            seen.insert(c.currentTimestamp());
        }
        for (int k = 0; k < 12; ++k) {
            c.playback()->step(1);
            seen.insert(c.currentTimestamp());
        }
        QVERIFY(c.timeAxis().hasFrames()); // a file with video: several frames per timestep
        QVERIFY(seen.size() >= 5);
        QCOMPARE(c.annotation()->timestepsWatched(), int(seen.size()));
        c.annotation()->setOutcome(Outcome::CleanSuccess);
        QCOMPARE(stored(*c.session(), index)->timestepsWatched, int(seen.size()));
        c.cancelTraining();
    }

    // Each change saves the count so far; another trajectory starts from nothing; coming back
    // keeps the stored count unless the new visit watched more.
    void countFollowsTheVisits()
    {
        auto session = newSession();
        const int success = firstInQueue(*session, true), failure = firstInQueue(*session, false);
        QVERIFY(success >= 0 && failure >= 0);
        QVERIFY(session->dataset()->trajectory(failure).numTimestamps > 9);
        AnnotationController controller(session.get());
        controller.setTrajectory(failure, -1);
        for (double p : {0.0, 1.0, 2.0, 3.0})
            controller.notePlayhead(p);
        controller.markDev(3);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 4);
        QCOMPARE(stored(*session, failure)->status, AnnotationStatus::Labeled);
        // Watching on after the label and changing it again: the new count is saved.
        for (double p : {4.0, 5.0, 3.0})
            controller.notePlayhead(p);
        controller.markDev(5);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 6);

        controller.setTrajectory(success, -1);
        QCOMPARE(controller.timestepsWatched(), 0);
        controller.notePlayhead(0.0);
        controller.setOutcome(Outcome::CleanSuccess);
        QCOMPARE(stored(*session, success)->timestepsWatched, 1);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 6); // untouched by the other visit

        // Back to the failure: a short look keeps the 6 already recorded ...
        controller.setTrajectory(failure, -1);
        controller.notePlayhead(5.0);
        QCOMPARE(controller.timestepsWatched(), 6);
        controller.markDev(4);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 6);
        // ... and a longer one raises it.
        for (int t = 0; t < 9; ++t)
            controller.notePlayhead(double(t));
        controller.markDev(6);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 9);
        // Undo brings back the earlier label with its earlier count.
        controller.undo();
        QCOMPARE(stored(*session, failure)->tDev, 4);
        QCOMPARE(stored(*session, failure)->timestepsWatched, 6);
    }
};

QTEST_MAIN(TestAnnotationController)
#include "tst_annotationcontroller.moc"
