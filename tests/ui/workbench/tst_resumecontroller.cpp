#include "workbenchtestdata.h"

#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"
#include "resumecontroller.h"

#include "data/rolloutdataset.h"
#include "store/workassignment.h"

#include <QSignalSpy>

#include <memory>

using namespace failurespot;
using namespace failurespot::testing;

// Where a project opens, with a controller and a queue panel but no window: a returning
// annotator is back at their unfinished trajectory, never on a finished label, and the first
// model's ranking moves the selection to the queue's top only until the annotator picks one.
class TestResumeController : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    QString m_fingerprint;

    // What the window's queue binder does, here without the window.
    struct Loop
    {
        WorkbenchController controller;
        QueuePanel queue;
        ResumeController resume{&controller, &queue};

        Loop()
        {
            queue.setModel(controller.queueModel());
            QObject::connect(&queue, &QueuePanel::currentTrajectoryChanged, &controller, &WorkbenchController::setCurrentTrajectory);
        }
    };

    QString keyOf(int index) const
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"));
        return s.dataset()->trajectory(index).key;
    }

    // Labels trajectory `index` as this annotator, finished or not, straight in the database.
    void label(int index, AnnotationStatus status)
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"));
        const bool success = s.dataset()->trajectory(index).success;
        Annotation a = labelBy(s, index, QStringLiteral("tester"), success ? Outcome::CleanSuccess : Outcome::Failure, success ? -1 : 2);
        a.status = status;
        if (status == AnnotationStatus::Skipped)
            a.outcome.reset();
        s.save(a);
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("resumecontroller"));
        m_path = simulate(m_dir, 2, 8);
        m_fingerprint = WorkbenchSession(m_path, QStringLiteral("tester")).fingerprint();
    }

    void resumeAt_data()
    {
        QTest::addColumn<int>("index");
        QTest::addColumn<int>("status"); // -1: no label
        QTest::addColumn<bool>("resumes");
        QTest::newRow("no label yet") << 3 << -1 << true;
        QTest::newRow("skipped is unfinished") << 4 << int(AnnotationStatus::Skipped) << true;
        QTest::newRow("labeled is finished") << 5 << int(AnnotationStatus::Labeled) << false;
        QTest::newRow("needs review is finished") << 6 << int(AnnotationStatus::NeedsReview) << false;
    }

    void resumeAt()
    {
        QFETCH(int, index);
        QFETCH(int, status);
        QFETCH(bool, resumes);
        if (status >= 0)
            label(index, AnnotationStatus(status));
        const WorkbenchSession s(m_path, QStringLiteral("tester"));
        const std::optional<int> at = ResumeController::resumeAt(s, s.dataset()->trajectory(index).key);
        QCOMPARE(at.has_value(), resumes);
        if (resumes)
            QCOMPARE(*at, index);
    }

    void unknownKeyDoesNotResume()
    {
        const WorkbenchSession s(m_path, QStringLiteral("tester"));
        QVERIFY(!ResumeController::resumeAt(s, QStringLiteral("no-such-trajectory")).has_value());
        QVERIFY(!ResumeController::resumeAt(s, QString()).has_value());
    }

    // Unlabeled, remembered: back there at once, and the first model does not move it.
    void returningAnnotatorResumesWhereTheyWere()
    {
        const int last = 9;
        WorkbenchSettings::lastTrajectory(m_fingerprint).set(keyOf(last));
        Loop loop;
        QSignalSpy adopted(&loop.controller, &WorkbenchController::modelAdopted);
        QVERIFY(loop.controller.open(m_path));
        QTRY_COMPARE(loop.controller.currentTrajectory(), last);
        QCOMPARE(loop.queue.currentTrajectory(), last);
        QVERIFY(!loop.resume.followsTop());
        QTRY_VERIFY_WITH_TIMEOUT(!adopted.isEmpty(), 60000);
        QCOMPARE(loop.controller.currentTrajectory(), last);
    }

    // A finished label is not resumed: the first unfinished trajectory is shown, then the
    // first model's top unfinished one; whatever is shown is remembered for next time.
    void finishedLabelIsNotResumed()
    {
        const int last = 5; // labeled in resumeAt
        WorkbenchSettings::lastTrajectory(m_fingerprint).set(keyOf(last));
        Loop loop;
        QSignalSpy adopted(&loop.controller, &WorkbenchController::modelAdopted);
        QVERIFY(loop.controller.open(m_path));
        QTRY_VERIFY(loop.controller.currentTrajectory() >= 0);
        const int shown = loop.controller.currentTrajectory();
        QVERIFY(shown != last);
        const std::optional<Annotation> label = loop.controller.session()->annotation(shown);
        QVERIFY(!label || !isFinished(label->status));
        QCOMPARE(WorkbenchSettings::lastTrajectory(m_fingerprint).get(), keyOf(shown));
        if (!adopted.isEmpty())
            QSKIP("the model arrived before the first trajectory was shown");
        QVERIFY(loop.resume.followsTop());

        QTRY_VERIFY_WITH_TIMEOUT(!adopted.isEmpty(), 60000);
        QVERIFY(!loop.resume.followsTop());
        // The top of the ranked queue that is not finished.
        const QueueFilterProxy *proxy = loop.queue.proxy();
        int top = -1;
        for (int row = 0; row < proxy->rowCount() && top < 0; ++row) {
            const int index = proxy->index(row, 0).data(QueueModel::IndexRole).toInt();
            const std::optional<Annotation> a = loop.controller.session()->annotation(index);
            if (!a || !isFinished(a->status))
                top = index;
        }
        QCOMPARE(loop.controller.currentTrajectory(), top);
    }

    // The annotator's own pick before the first model stays when the model arrives.
    void annotatorsChoiceStaysWhenTheModelArrives()
    {
        WorkbenchSettings::lastTrajectory(m_fingerprint).set(QString());
        Loop loop;
        QSignalSpy adopted(&loop.controller, &WorkbenchController::modelAdopted);
        QVERIFY(loop.controller.open(m_path));
        QTRY_VERIFY(loop.controller.currentTrajectory() >= 0);
        if (!adopted.isEmpty())
            QSKIP("the model arrived before the annotator could choose");
        const int chosen = loop.controller.currentTrajectory() == 12 ? 13 : 12;
        loop.queue.selectTrajectory(chosen);
        QCOMPARE(loop.controller.currentTrajectory(), chosen);
        QVERIFY(!loop.resume.followsTop());
        QTRY_VERIFY_WITH_TIMEOUT(!adopted.isEmpty(), 60000);
        QCOMPARE(loop.controller.currentTrajectory(), chosen);
    }
};

QTEST_MAIN(TestResumeController)
#include "tst_resumecontroller.moc"
