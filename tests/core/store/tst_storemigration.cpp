#include "pgtestserver.h"
#include "storetestlabels.h"
#include "store/labelstore.h"
#include "store/storebackend.h"
#include "store/storeerror.h"
#include "store/storemigration.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace failurespot;

// copyLabelStore: a project moved SQLite -> PostgreSQL -> SQLite arrives identical, table by
// table and row by row, and keeps working there (undo, redo, new ids).
class TestStoreMigration : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<PgTestServer> m_server;
    const QString m_dataset = QStringLiteral("fp-move");

    Annotation label(const QString &trajectory, const QString &annotator, int tDev) const
    {
        Annotation a = failureLabel(m_dataset, trajectory, annotator, tDev);
        a.secondsSpent = 1.0 / 3.0;
        a.timestepsWatched = tDev + 11; // T = 30
        a.note = QStringLiteral("grip slips, 'twice' \\ then drops");
        return a;
    }

    void fill(LabelStore &store) const
    {
        std::vector<TrajectoryRecord> records;
        for (int k = 0; k < 5; ++k)
            records.push_back({QStringLiteral("demo_%1").arg(k), k % 2, QStringLiteral("pick"), 30, k == 4 ? std::optional<bool>(true) : false});
        store.registerDataset(m_dataset, QStringLiteral("/data/move.h5"), QStringLiteral("pi0"), records);
        for (int k = 0; k < 4; ++k) {
            store.save(label(QStringLiteral("demo_%1").arg(k), QStringLiteral("ann"), k + 2));
            store.save(label(QStringLiteral("demo_%1").arg(k), QStringLiteral("bob"), k + 3));
        }
        store.save(label(QStringLiteral("demo_0"), QStringLiteral("ann"), 9));
        store.undo(QStringLiteral("ann"));
        store.undo(QStringLiteral("ann"));
        store.redo(QStringLiteral("ann")); // ann can redo one more
        ModelVersion m;
        m.dataset = m_dataset;
        m.kind = QStringLiteral("lstm");
        m.metrics = QJsonObject{{QStringLiteral("auroc"), 0.8125}};
        m.parent = store.addModelVersion(m);
        SelectionRound r;
        r.dataset = m_dataset;
        r.strategy = QStringLiteral("entropy");
        r.budget = 2;
        r.modelVersion = store.addModelVersion(m);
        r.queue = {{QStringLiteral("demo_4"), 0.6931471805599453}, {QStringLiteral("demo_1"), 0.1}};
        store.addRound(r);
    }

    // Every row of every table as text, outside LabelStore.
    static QStringList dump(const QString &location)
    {
        QStringList out;
        {
            QSqlDatabase db = StoreBackend::forLocation(location).open(QStringLiteral("dump"), 1000);
            for (const char *table : {"datasets", "trajectories", "annotations", "events", "model_versions", "rounds", "round_entries"}) {
                QSqlQuery q(db);
                const bool entries = QByteArray(table) == "round_entries";
                if (!q.exec(QStringLiteral("SELECT * FROM %1 ORDER BY %2").arg(QLatin1String(table), entries ? QStringLiteral("round_id, rank") : QStringLiteral("id"))))
                    qFatal("dump of %s failed", table);
                while (q.next()) {
                    QStringList row{QLatin1String(table)};
                    for (int c = 0; c < q.record().count(); ++c)
                        row << q.record().fieldName(c) + u'=' + (q.isNull(c) ? QStringLiteral("NULL") : q.value(c).toString());
                    out << row.join(u'|');
                }
            }
        }
        QSqlDatabase::removeDatabase(QStringLiteral("dump"));
        return out;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        FS_START_PG_TEST_SERVER_OR_SKIP(m_server);
    }

    void roundTripIsIdentical()
    {
        const QString first = m_dir.filePath(QStringLiteral("first.db")), back = m_dir.filePath(QStringLiteral("back.db"));
        const QString server = m_server->createDatabase(QStringLiteral("roundtrip"));
        QVERIFY(!server.isEmpty());
        {
            LabelStore a(first), pg(server), b(back);
            fill(a);
            std::vector<long long> seen;
            const qint64 there = copyLabelStore(a, pg, false, [&](long long done, long long total, const QString &) {
                seen.push_back(done);
                return done <= total;
            });
            QVERIFY(there > 30);
            QVERIFY(!seen.empty());
            QCOMPARE(seen.back(), there);
            QCOMPARE(copyLabelStore(pg, b, false), there);
        }
        const QStringList original = dump(first);
        QCOMPARE(dump(server), original);
        QCOMPARE(dump(back), original);

        // The copy works as the original did: ann's redo chain, bob's undo, fresh ids.
        LabelStore pg(server);
        const auto redone = pg.redo(QStringLiteral("ann"));
        QVERIFY(redone);
        QCOMPARE(redone->state->tDev, 9);
        QCOMPARE(redone->state->timestepsWatched, 20); // the event log's copy carries it too
        QCOMPARE(pg.undo(QStringLiteral("bob"))->trajectory, QStringLiteral("demo_3"));
        pg.save(label(QStringLiteral("demo_1"), QStringLiteral("carol"), 7));
        QVERIFY(pg.addModelVersion(ModelVersion{0, m_dataset, QStringLiteral("mlp"), 0, {}, {}, {}, {}}) > 2);
        QCOMPARE(pg.rounds(m_dataset).front().queue.front().second, 0.6931471805599453);
    }

    void refusesANonEmptyTargetUnlessForced()
    {
        const QString source = m_dir.filePath(QStringLiteral("source.db"));
        const QString server = m_server->createDatabase(QStringLiteral("nonempty"));
        LabelStore from(source), to(server);
        fill(from);
        to.registerDataset(QStringLiteral("other"), QStringLiteral("/x.h5"), QString(), {{QStringLiteral("t"), 0, QString(), 5, false}});
        try {
            copyLabelStore(from, to, false);
            QFAIL("a non-empty target must be refused");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Conflict);
            QVERIFY2(e.text().contains(server) && e.text().contains(QStringLiteral("--force")), qPrintable(e.text()));
        }
        QCOMPARE(to.datasets(), QStringList{QStringLiteral("other")}); // untouched
        copyLabelStore(from, to, true);
        QCOMPARE(dump(server), dump(source));
    }

    void cancelLeavesTheTargetEmpty()
    {
        const QString server = m_server->createDatabase(QStringLiteral("cancelled"));
        LabelStore from(m_dir.filePath(QStringLiteral("cancel.db"))), to(server);
        fill(from);
        QVERIFY_THROWS_EXCEPTION(Cancelled, copyLabelStore(from, to, false, [](long long, long long, const QString &) { return false; }));
        QVERIFY(to.datasets().isEmpty());
        QVERIFY_THROWS_EXCEPTION(StoreError, copyLabelStore(from, from, true)); // never onto itself
    }
};

QTEST_GUILESS_MAIN(TestStoreMigration)
#include "tst_storemigration.moc"
