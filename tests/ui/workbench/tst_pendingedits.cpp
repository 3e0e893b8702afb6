#include "workbenchtestdata.h"

#include "pendingedits.h"

#include "store/labelstore.h"

#include <QSignalSpy>

#include <memory>

using namespace failurespot;
using namespace failurespot::testing;

// The edits a database refused for a passing reason, on their own (a session, no window): kept
// while the database is away, saved once it is back, never written over a change made
// meanwhile, and dropped with the reason when the refusal is for good.
class TestPendingEdits : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    FreshSessions m_sessions{m_dir, QStringLiteral("pending")};

    std::unique_ptr<WorkbenchSession> newSession() { return m_sessions.open(m_path); }

    // A colleague labels a failure (t_dev 9) after this annotator's edit of it (t_dev 4) was
    // made but before it could be saved; the edit is then retried once.
    static int keepAnEditAColleagueOvertook(WorkbenchSession &s, PendingEdits &pending)
    {
        const int i = firstInQueue(s, false);
        const qint64 base = s.trajectoryEventId(i);
        LabelStore(s.databasePath()).save(labelBy(s, i, QStringLiteral("colleague"), Outcome::Failure, 9));
        pending.keep(i, labelBy(s, i, QStringLiteral("tester"), Outcome::Failure, 4), base);
        pending.retryNow();
        return i;
    }

    static std::optional<Annotation> stored(const WorkbenchSession &s, int index, const QString &annotator)
    {
        return LabelStore(s.databasePath()).find(s.fingerprint(), s.dataset()->trajectory(index).key, annotator);
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("pendingedits"));
        m_path = simulate(m_dir, 1, 10);
    }

    // While another writer holds the database nothing is written; once it lets go, the kept
    // edit is saved by the next try, as it was made.
    void anEditKeptDuringAnOutageIsSavedWhenTheDatabaseIsBack()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(60000); // the test drives the retries
        QSignalSpy saved(&pending, &PendingEdits::saved);
        const int i = firstInQueue(*s, false);
        const qint64 base = s->trajectoryEventId(i);
        {
            DatabaseLocker lock(s->databasePath());
            pending.keep(i, labelBy(*s, i, QStringLiteral("tester"), Outcome::Failure, 3), base);
            pending.retryNow();
            QCOMPARE(saved.count(), 0);
            QCOMPARE(pending.count(), 1);
            QVERIFY(pending.pending(i).has_value());
        }
        QVERIFY(!stored(*s, i, QStringLiteral("tester")).has_value());
        pending.retryNow();
        QCOMPARE(saved.count(), 1);
        QCOMPARE(saved.first().first().toInt(), i);
        QCOMPARE(pending.count(), 0);
        QVERIFY(!pending.pending(i).has_value());
        QCOMPARE(stored(*s, i, QStringLiteral("tester"))->tDev, 3);
    }

    // The timer does the retrying by itself while an edit waits.
    void theTimerRetriesWithoutBeingAsked()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(50);
        QSignalSpy saved(&pending, &PendingEdits::saved);
        const int i = firstInQueue(*s, false);
        pending.keep(i, labelBy(*s, i, QStringLiteral("tester"), Outcome::Failure, 5), s->trajectoryEventId(i));
        QVERIFY(saved.wait(10000));
        QCOMPARE(stored(*s, i, QStringLiteral("tester"))->tDev, 5);
    }

    // A second edit of the same trajectory during the outage replaces the first: one save, of
    // the newest.
    void aNewerEditOfTheSameTrajectoryReplacesTheOlder()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(60000);
        QSignalSpy saved(&pending, &PendingEdits::saved);
        QSignalSpy conflicted(&pending, &PendingEdits::conflicted);
        const int i = firstInQueue(*s, false);
        const qint64 base = s->trajectoryEventId(i);
        pending.keep(i, labelBy(*s, i, QStringLiteral("tester"), Outcome::Failure, 2), base);
        pending.keep(i, labelBy(*s, i, QStringLiteral("tester"), Outcome::Failure, 7), base);
        QCOMPARE(pending.count(), 1);
        QCOMPARE(pending.pending(i)->tDev, 7);
        pending.retryNow();
        QCOMPARE(saved.count(), 1);
        QCOMPARE(conflicted.count(), 0); // both were made on the same stored state
        QCOMPARE(stored(*s, i, QStringLiteral("tester"))->tDev, 7);
    }

    // Someone else labelled the trajectory meanwhile: the edit is not written over it but waits
    // for the annotator, with a description of the other change; keeping it saves it.
    void aChangeMadeMeanwhileIsAConflictSettledByKeepingMine()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(60000);
        QSignalSpy saved(&pending, &PendingEdits::saved);
        QSignalSpy conflicted(&pending, &PendingEdits::conflicted);
        const int i = keepAnEditAColleagueOvertook(*s, pending);
        QCOMPARE(saved.count(), 0);
        QCOMPARE(conflicted.count(), 1);
        QCOMPARE(conflicted.first().at(0).toInt(), i);
        QCOMPARE(conflicted.first().at(1).value<Annotation>().tDev, 4);
        QVERIFY2(conflicted.first().at(2).toString().contains(QStringLiteral("colleague")), qPrintable(conflicted.first().at(2).toString()));
        QVERIFY(!stored(*s, i, QStringLiteral("tester")).has_value());
        // A conflicted edit is not retried: it waits for the annotator.
        pending.retryNow();
        QCOMPARE(conflicted.count(), 1);
        QCOMPARE(pending.count(), 1);
        pending.resolve(i, /*keepMine=*/true);
        QCOMPARE(saved.count(), 1);
        QCOMPARE(pending.count(), 0);
        QCOMPARE(stored(*s, i, QStringLiteral("tester"))->tDev, 4);
        QCOMPARE(stored(*s, i, QStringLiteral("colleague"))->tDev, 9);
    }

    void aConflictSettledByKeepingTheirsDropsMine()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(60000);
        QSignalSpy saved(&pending, &PendingEdits::saved);
        QSignalSpy discarded(&pending, &PendingEdits::discarded);
        const int i = keepAnEditAColleagueOvertook(*s, pending);
        pending.resolve(i, /*keepMine=*/false);
        QCOMPARE(discarded.count(), 1);
        QCOMPARE(discarded.first().first().toInt(), i);
        QCOMPARE(saved.count(), 0);
        QCOMPARE(pending.count(), 0);
        QVERIFY(!stored(*s, i, QStringLiteral("tester")).has_value());
    }

    // A refusal that no retry can change (a recovery time on a failure) drops the edit with the
    // database's reason instead of retrying it for ever; the other edits are still saved.
    void aRefusalForGoodIsDroppedWithTheReason()
    {
        auto s = newSession();
        PendingEdits pending(s.get());
        pending.setRetryInterval(60000);
        QSignalSpy saved(&pending, &PendingEdits::saved);
        QSignalSpy failed(&pending, &PendingEdits::resolveFailed);
        const int bad = firstInQueue(*s, false);
        const int good = firstInQueue(*s, true);
        QVERIFY(bad >= 0 && good >= 0);
        Annotation invalid = labelBy(*s, bad, QStringLiteral("tester"), Outcome::Failure, 6);
        invalid.tRec = 8; // only a recovered success has one
        pending.keep(bad, invalid, s->trajectoryEventId(bad));
        pending.keep(good, labelBy(*s, good, QStringLiteral("tester"), Outcome::CleanSuccess, -1), s->trajectoryEventId(good));
        pending.retryNow();
        QCOMPARE(failed.count(), 1);
        QVERIFY2(failed.first().first().toString().contains(s->dataset()->trajectory(bad).key), qPrintable(failed.first().first().toString()));
        QCOMPARE(saved.count(), 1);
        QCOMPARE(saved.first().first().toInt(), good);
        QCOMPARE(pending.count(), 0);
        QVERIFY(!stored(*s, bad, QStringLiteral("tester")).has_value());
    }
};

QTEST_MAIN(TestPendingEdits)
#include "tst_pendingedits.moc"
