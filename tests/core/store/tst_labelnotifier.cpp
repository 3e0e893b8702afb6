#include "bothbackendstest.h"
#include "store/labelchangenotifier.h"
#include "store/labelstore.h"
#include "store/storeerror.h"
#include "storetestlabels.h"

#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace failurespot;

// Live updates on both backends: latestEventId/eventsSince, and LabelChangeNotifier reporting
// a change made by another store or another process (NOTIFY on PostgreSQL, polling on SQLite).
class TestLabelNotifier : public BothBackendsTest
{
    Q_OBJECT

private:
    const QString m_dataset = QStringLiteral("fp-live");

    std::unique_ptr<LabelStore> freshStore()
    {
        auto store = std::make_unique<LabelStore>(freshLocation());
        std::vector<TrajectoryRecord> records;
        for (int k = 0; k < 3; ++k)
            records.push_back({QStringLiteral("traj-%1").arg(k), 0, QStringLiteral("task"), 100, false});
        store->registerDataset(m_dataset, QStringLiteral("/data/live.h5"), QStringLiteral("pi0"), records);
        return store;
    }

private Q_SLOTS:
    void eventsSinceReturnsOnlyNewEvents()
    {
        auto store = freshStore();
        QCOMPARE(store->latestEventId(m_dataset), 0);
        QCOMPARE(store->latestEventId(QStringLiteral("unknown")), 0);
        store->save(failureLabel(m_dataset, QStringLiteral("traj-0"), QStringLiteral("ann"), 3));
        const qint64 first = store->latestEventId(m_dataset);
        QVERIFY(first > 0);
        QVERIFY(store->eventsSince(m_dataset, first).empty());
        store->save(failureLabel(m_dataset, QStringLiteral("traj-1"), QStringLiteral("bob"), 4));
        store->undo(QStringLiteral("bob"));
        const std::vector<StoreEvent> since = store->eventsSince(m_dataset, first);
        QCOMPARE(since.size(), size_t(2));
        QCOMPARE(since[0].kind, QStringLiteral("save"));
        QCOMPARE(since[0].trajectory, QStringLiteral("traj-1"));
        QCOMPARE(since[1].kind, QStringLiteral("undo"));
        QCOMPARE(store->latestEventId(m_dataset), since[1].id);
        QCOMPARE(store->eventsSince(m_dataset, 0).size(), size_t(3));
    }

    // Another store (another connection, as another workbench would have) saves and undoes;
    // each change is reported once, with the fingerprint. On PostgreSQL the poll interval is
    // far longer than the wait, so only the server's notification can deliver it.
    void reportsChangesOfAnotherStore()
    {
        auto store = freshStore();
        LabelChangeNotifier notifier(store->path(), m_postgres ? 600000 : 200);
        QCOMPARE(notifier.usesServerNotifications(), m_postgres);
        QSignalSpy spy(&notifier, &LabelChangeNotifier::changed);
        LabelStore other(store->path());
        other.save(failureLabel(m_dataset, QStringLiteral("traj-2"), QStringLiteral("bob"), 5));
        QTRY_COMPARE_WITH_TIMEOUT(spy.count(), 1, 5000);
        QCOMPARE(spy.at(0).at(0).toString(), m_dataset);
        other.undo(QStringLiteral("bob"));
        QTRY_COMPARE_WITH_TIMEOUT(spy.count(), 2, 5000);
        QTest::qWait(500);
        QCOMPARE(spy.count(), 2); // no echo, no duplicate
    }

    // Team mode: a taxonomy change by another client arrives as taxonomyChanged, once, and not
    // as a label change. On PostgreSQL only the notification can deliver it in time.
    void reportsTaxonomyChangesOfAnotherStore()
    {
        auto store = freshStore();
        LabelChangeNotifier notifier(store->path(), m_postgres ? 600000 : 200);
        QSignalSpy taxonomy(&notifier, &LabelChangeNotifier::taxonomyChanged);
        QSignalSpy labels(&notifier, &LabelChangeNotifier::changed);
        LabelStore other(store->path());
        other.addMode({QStringLiteral("object-slip"), QStringLiteral("object slip"), QString(), 0, false}, QStringLiteral("lead"));
        QTRY_COMPARE_WITH_TIMEOUT(taxonomy.count(), 1, 5000);
        other.setModeRetired(QStringLiteral("object-slip"), true, QStringLiteral("lead"));
        QTRY_COMPARE_WITH_TIMEOUT(taxonomy.count(), 2, 5000);
        QTest::qWait(m_postgres ? 100 : 400);
        QCOMPARE(taxonomy.count(), 2);
        QCOMPARE(labels.count(), 0);
    }

    void defaultIntervalReportsAChildProcessSave()
    {
        auto store = freshStore();
        LabelChangeNotifier notifier(store->path()); // 2 s poll on SQLite
        QSignalSpy spy(&notifier, &LabelChangeNotifier::changed);
        QProcess worker;
        worker.start(QStringLiteral(FS_STORE_WORKER),
                     {QStringLiteral("write"), store->path(), m_dataset, QStringLiteral("child"), QStringLiteral("1"), QStringLiteral("7")});
        QVERIFY(worker.waitForFinished(10000));
        QCOMPARE(worker.exitCode(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(spy.count() >= 1, 5000);
        QCOMPARE(spy.at(0).at(0).toString(), m_dataset);
        QCOMPARE(store->find(m_dataset, QStringLiteral("traj-0"), QStringLiteral("child"))->tDev, 7);
    }

    // A server restart drops the listening session: the notifier's check re-subscribes and
    // reports what changed while it was not listening, then hears notifications again.
    void resubscribesAfterAServerRestart()
    {
        if (!m_postgres)
            QSKIP("PostgreSQL only");
        auto store = freshStore();
        LabelChangeNotifier notifier(store->path(), 300);
        QSignalSpy spy(&notifier, &LabelChangeNotifier::changed);
        QVERIFY2(m_server->restart(), qPrintable(m_server->error()));
        LabelStore other(store->path());
        other.save(failureLabel(m_dataset, QStringLiteral("traj-1"), QStringLiteral("bob"), 2));
        QTRY_VERIFY_WITH_TIMEOUT(spy.count() >= 1, 10000);
        QTest::qWait(700); // the check has re-subscribed by now
        const qsizetype before = spy.count();
        other.save(failureLabel(m_dataset, QStringLiteral("traj-1"), QStringLiteral("bob"), 3));
        QTRY_VERIFY_WITH_TIMEOUT(spy.count() > before, 5000);
        QVERIFY(notifier.usesServerNotifications());
    }
};

QTEST_GUILESS_MAIN(TestLabelNotifier)
#include "tst_labelnotifier.moc"
