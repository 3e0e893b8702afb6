#include "bothbackendstest.h"
#include "oldschemadatabase.h"
#include "storetestlabels.h"
#include "store/labelstore.h"
#include "store/labeltime.h"
#include "store/schemamigrator.h"
#include "store/storebackend.h"
#include "store/storeerror.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <functional>
#include <memory>
#include <thread>

using namespace failurespot;
using Edit = std::function<void(Annotation &)>;
Q_DECLARE_METATYPE(Edit)

// The label store's contract, on both backends (every test runs once per row of
// initTestCase_data: "sqlite" and "postgresql"): validation before any write, durable saves with
// an event log, undo/redo across trajectories, schema migrations, the writer lock, the recorded
// labeling times.
class TestLabelStore : public BothBackendsTest
{
    Q_OBJECT

private:
    const QString m_dataset = QStringLiteral("fp-sample");

    // A connection of its own, outside LabelStore (closed by the caller's removeDatabase).
    static QSqlDatabase rawConnection(const QString &location, const QString &name)
    {
        return StoreBackend::forLocation(location).open(name, 1000);
    }

    std::unique_ptr<LabelStore> freshStore()
    {
        auto store = std::make_unique<LabelStore>(freshLocation());
        store->registerDataset(m_dataset, QStringLiteral("/data/sample.h5"), QStringLiteral("pi0"),
                               {{QStringLiteral("ok"), 0, QStringLiteral("task"), 10, true},
                                {QStringLiteral("bad"), 0, QStringLiteral("task"), 12, false},
                                {QStringLiteral("unknown-outcome"), 1, QStringLiteral("task"), 8, std::nullopt}});
        return store;
    }

    Annotation failure(int tDev = 4) const
    {
        return failureLabel(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"), tDev);
    }

    // failure(tDev) with what labeling it cost.
    Annotation timedFailure(int tDev, double seconds, int timesteps) const
    {
        Annotation a = failure(tDev);
        a.secondsSpent = seconds;
        a.timestepsWatched = timesteps;
        return a;
    }

private Q_SLOTS:
    void schemaIsCurrentAndGuarded()
    {
        auto store = freshStore();
        QCOMPARE(store->schemaVersion(), SchemaMigrator::latestVersion());
        QVERIFY(SchemaMigrator::latestVersion() >= 2);
    }

    void upgradesAVersionOneDatabase()
    {
        // A version-1 database made here, with data, then opened by the current code.
        const UpgradedDatabase u = upgradeOldSchemaDatabase(freshLocation(), 1);
        QVERIFY2(u.error.isEmpty(), qPrintable(u.error));
        QCOMPARE(u.old->tDev, 7);
        QCOMPARE(u.old->failureMode, QString()); // the column version 2 added
        Annotation tagged = *u.old;
        tagged.failureMode = QStringLiteral("stagnation");
        QCOMPARE(u.store->save(tagged).failureMode, QStringLiteral("stagnation"));
    }

    // Step 5 (timesteps_watched): a version-4 database with a tagged label opens as the current
    // version; the label is intact with 0 timesteps watched ("not measured"), and the new column
    // takes values. (The newest step's test, with the guard, is in tst_storeroles.)
    void upgradesAVersionFourDatabase()
    {
        const QString path = freshLocation();
        const UpgradedDatabase u = upgradeOldSchemaDatabase(path, 4, QStringLiteral("drop"));
        QVERIFY2(u.error.isEmpty(), qPrintable(u.error));
        const Annotation &old = *u.old;
        QCOMPARE(old.tDev, 7);
        QCOMPARE(old.failureMode, QStringLiteral("drop"));
        QCOMPARE(old.status, AnnotationStatus::Labeled);
        QCOMPARE(old.created, QDateTime::fromString(QStringLiteral("2026-01-01T00:00:00.000Z"), Qt::ISODateWithMs));
        QCOMPARE(old.timestepsWatched, 0);
        Annotation watched = old;
        watched.timestepsWatched = 20; // T = 20: every timestep
        u.store->save(watched);
        QCOMPARE(u.store->find(QStringLiteral("fp"), QStringLiteral("demo_0"), QStringLiteral("old"))->timestepsWatched, 20);
        // Opening it again applies nothing twice.
        LabelStore again(path);
        QCOMPARE(again.schemaVersion(), SchemaMigrator::latestVersion());
        QCOMPARE(again.annotations(QStringLiteral("fp")).size(), size_t(1));
    }

    void refusesANewerSchema()
    {
        const QString path = freshLocation();
        {
            LabelStore store(path);
        }
        {
            QSqlDatabase db = rawConnection(path, QStringLiteral("future"));
            QVERIFY(QSqlQuery(db).exec(QStringLiteral("INSERT INTO schema_version VALUES (99, 'later')")));
            db.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("future"));
        try {
            LabelStore store(path);
            QFAIL("a newer schema must be refused");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Schema);
            QVERIFY(e.text().contains(QStringLiteral("newer")));
        }
    }

    void savesAndReads()
    {
        auto store = freshStore();
        Annotation a = failure();
        a.note = QStringLiteral("misses the bowl");
        a.secondsSpent = 12.5;
        a.timestepsWatched = 9;
        a.failureMode = QStringLiteral("repeated-grasp");
        const Annotation stored = store->save(a);
        QVERIFY(stored.id > 0);
        QVERIFY(stored.created.isValid());
        const auto back = store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"));
        QVERIFY(back);
        QVERIFY(back->sameLabel(a));
        QCOMPARE(back->secondsSpent, 12.5);
        QCOMPARE(back->timestepsWatched, 9);
        QCOMPARE(store->annotations(m_dataset).size(), size_t(1));
        QCOMPARE(store->events(m_dataset).size(), size_t(1));
    }

    void rejectsInvalid_data()
    {
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("words");
        QTest::newRow("t_dev beyond T") << Edit([](Annotation &a) { a.tDev = 12; }) << "t_dev" << "outside [0, T = 12)";
        QTest::newRow("negative t_dev") << Edit([](Annotation &a) { a.tDev = -5; }) << "t_dev" << "outside";
        QTest::newRow("failure with t_rec") << Edit([](Annotation &a) { a.tRec = 8; }) << "t_rec" << "only a recovered success";
        QTest::newRow("failure without onset") << Edit([](Annotation &a) { a.tDev = -1; }) << "t_dev" << "needs its onset";
        QTest::newRow("success labeled failure") << Edit([](Annotation &a) { a.trajectory = QStringLiteral("ok"); a.tDev = 2; })
                                                 << "outcome" << "succeeded";
        QTest::newRow("failed rollout labeled success") << Edit([](Annotation &a) { a.outcome = Outcome::CleanSuccess; a.tDev = -1; })
                                                        << "outcome" << "can only be labeled a failure";
        QTest::newRow("t_rec before t_dev") << Edit([](Annotation &a) {
            a.trajectory = QStringLiteral("ok");
            a.outcome = Outcome::Recovered;
            a.tDev = 6;
            a.tRec = 3;
        }) << "t_rec" << "must come after t_dev";
        QTest::newRow("recovered without t_rec") << Edit([](Annotation &a) {
            a.trajectory = QStringLiteral("ok");
            a.outcome = Outcome::Recovered;
        }) << "t_rec" << "needs its recovery time";
        QTest::newRow("clean success with onset") << Edit([](Annotation &a) {
            a.trajectory = QStringLiteral("ok");
            a.outcome = Outcome::CleanSuccess;
        }) << "t_dev" << "no failure onset";
        QTest::newRow("labeled without outcome") << Edit([](Annotation &a) { a.outcome.reset(); }) << "outcome" << "needs an outcome";
        QTest::newRow("unknown trajectory") << Edit([](Annotation &a) { a.trajectory = QStringLiteral("nope"); }) << "trajectory" << "unknown trajectory";
        QTest::newRow("no annotator") << Edit([](Annotation &a) { a.annotator.clear(); }) << "annotator" << "needs an annotator";
        QTest::newRow("timesteps watched beyond T") << Edit([](Annotation &a) { a.timestepsWatched = 13; }) << "timesteps_watched"
                                                    << "outside [0, T = 12]";
        QTest::newRow("negative timesteps watched") << Edit([](Annotation &a) { a.timestepsWatched = -1; }) << "timesteps_watched"
                                                    << "outside";
        QTest::newRow("unknown failure mode") << Edit([](Annotation &a) { a.failureMode = QStringLiteral("sneezing"); }) << "failure_mode" << "sneezing";
    }
    void rejectsInvalid()
    {
        QFETCH(Edit, edit);
        QFETCH(QString, field);
        QFETCH(QString, words);
        auto store = freshStore();
        Annotation a = failure();
        edit(a);
        try {
            store->save(a);
            QFAIL("the annotation should have been refused");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Validation);
            QCOMPARE(e.field(), field);
            QVERIFY2(e.text().contains(words), qPrintable(e.text()));
            QVERIFY2(e.text().contains(store->path()), qPrintable(e.text()));
            QVERIFY2(e.text().contains(a.trajectory), qPrintable(e.text()));
        }
        QVERIFY(store->annotations(m_dataset).empty()); // nothing written
        QVERIFY(store->events(m_dataset).empty());
        QVERIFY(store->unsaved().empty()); // invalid labels are not kept for saving elsewhere
    }

    // The event log carries the time and the timesteps watched: undo brings back the earlier
    // label's, redo the later one's.
    void undoRestoresTheRecordedCost()
    {
        auto store = freshStore();
        store->save(timedFailure(4, 8.5, 5));
        store->save(timedFailure(6, 21.25, 12));
        const auto undone = store->undo(QStringLiteral("ann"));
        QCOMPARE(undone->state->timestepsWatched, 5);
        const auto stored = store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"));
        QCOMPARE(stored->timestepsWatched, 5);
        QCOMPARE(stored->secondsSpent, 8.5);
        store->redo(QStringLiteral("ann"));
        QCOMPARE(store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"))->timestepsWatched, 12);
    }

    // What the cost model is fitted on: every annotator's counting label (labeled, or needs
    // review, with an outcome) with its seconds and timesteps, nothing else.
    void recordedTimesAreTheCountingLabels()
    {
        auto store = freshStore();
        store->save(timedFailure(4, 30.5, 12));
        Annotation bob = timedFailure(5, 41.0, 11);
        bob.annotator = QStringLiteral("bob");
        bob.status = AnnotationStatus::NeedsReview;
        store->save(bob);
        Annotation clean;
        clean.dataset = m_dataset;
        clean.trajectory = QStringLiteral("ok");
        clean.annotator = QStringLiteral("ann");
        clean.outcome = Outcome::CleanSuccess;
        clean.status = AnnotationStatus::Labeled;
        clean.secondsSpent = 6.0;
        clean.timestepsWatched = 3;
        store->save(clean);
        Annotation skipped = clean; // does not count
        skipped.trajectory = QStringLiteral("unknown-outcome");
        skipped.outcome.reset();
        skipped.status = AnnotationStatus::Skipped;
        skipped.secondsSpent = 2.0;
        skipped.timestepsWatched = 1;
        store->save(skipped);
        Annotation unfinished = failure(-1); // does not count: no onset yet, still unlabeled
        unfinished.annotator = QStringLiteral("carol");
        unfinished.status = AnnotationStatus::Unlabeled;
        unfinished.secondsSpent = 9.0;
        unfinished.timestepsWatched = 4;
        store->save(unfinished);

        const std::vector<LabelTime> times = recordedLabelTimes(*store, m_dataset);
        // Store order: trajectory ("ok" before "bad"), then annotator.
        QCOMPARE(times.size(), size_t(3));
        QCOMPARE(times[0].seconds, 6.0);
        QCOMPARE(times[0].timestepsWatched, 3);
        QCOMPARE(times[1].seconds, 30.5);
        QCOMPARE(times[1].timestepsWatched, 12);
        QCOMPARE(times[2].seconds, 41.0);
        QCOMPARE(times[2].timestepsWatched, 11);
        QVERIFY(recordedLabelTimes(*store, QStringLiteral("no-such-dataset")).empty());
    }

    void batchesLandWholeOrNotAtAll()
    {
        auto store = freshStore();
        Annotation good = failure(3);
        Annotation bad = failure(99); // beyond T
        bad.annotator = QStringLiteral("other");
        QVERIFY_THROWS_EXCEPTION(StoreError, store->saveAll({good, bad}, false));
        QVERIFY(store->annotations(m_dataset).empty());
        // Imports keep the given times.
        good.created = QDateTime::fromString(QStringLiteral("2026-01-02T03:04:05.006Z"), Qt::ISODateWithMs);
        good.updated = good.created.addSecs(60);
        const auto stored = store->saveAll({good}, true);
        QCOMPARE(stored.front().created, good.created);
        QCOMPARE(store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"))->updated, good.updated);
    }

    void statusWithoutOutcomeIsAllowed()
    {
        auto store = freshStore();
        Annotation a = failure(-1);
        a.outcome.reset();
        a.status = AnnotationStatus::Skipped;
        QCOMPARE(store->save(a).status, AnnotationStatus::Skipped);
        a.status = AnnotationStatus::Unclear;
        a.trajectory = QStringLiteral("unknown-outcome");
        store->save(a);
        QCOMPARE(store->annotations(m_dataset).size(), size_t(2));
    }

    void undoRedoAcrossTrajectories()
    {
        auto store = freshStore();
        store->save(failure(4));
        store->save(failure(6));
        Annotation ok;
        ok.dataset = m_dataset;
        ok.trajectory = QStringLiteral("ok");
        ok.outcome = Outcome::CleanSuccess;
        ok.status = AnnotationStatus::Labeled;
        ok.annotator = QStringLiteral("ann");
        store->save(ok);

        auto r = store->undo(QStringLiteral("ann"));
        QVERIFY(r);
        QCOMPARE(r->trajectory, QStringLiteral("ok"));
        QVERIFY(!r->state); // it had no annotation before
        QVERIFY(!store->find(m_dataset, QStringLiteral("ok"), QStringLiteral("ann")));

        r = store->undo(QStringLiteral("ann"));
        QCOMPARE(r->trajectory, QStringLiteral("bad"));
        QCOMPARE(r->state->tDev, 4);
        QCOMPARE(store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"))->tDev, 4);

        r = store->redo(QStringLiteral("ann"));
        QCOMPARE(r->state->tDev, 6);
        r = store->redo(QStringLiteral("ann"));
        QCOMPARE(r->trajectory, QStringLiteral("ok"));
        QVERIFY(r->state);
        QVERIFY(!store->redo(QStringLiteral("ann"))); // nothing left to redo

        // A new change ends the redo chain.
        store->undo(QStringLiteral("ann"));
        store->save(failure(9));
        QVERIFY(!store->redo(QStringLiteral("ann")));
        // Another annotator's history is separate.
        QVERIFY(!store->undo(QStringLiteral("someone else")));
        // The log is append-only: 4 saves, 3 undos, 2 redos.
        QCOMPARE(store->events(m_dataset).size(), size_t(4 + 3 + 2));
    }

    void modelVersionsAndRounds()
    {
        auto store = freshStore();
        ModelVersion m;
        m.dataset = m_dataset;
        m.kind = QStringLiteral("mlp");
        m.metrics = QJsonObject{{QStringLiteral("auroc"), 0.8}};
        m.filePath = QStringLiteral("/models/v1.fsmodel");
        qint64 v1 = 0;
        try {
            v1 = store->addModelVersion(m);
        } catch (const StoreError &e) {
            QFAIL(qPrintable(e.text()));
        }
        m.parent = v1;
        const qint64 v2 = store->addModelVersion(m);
        SelectionRound r;
        r.dataset = m_dataset;
        r.strategy = QStringLiteral("entropy");
        r.budget = 2;
        r.modelVersion = v2;
        r.queue = {{QStringLiteral("bad"), 0.69}, {QStringLiteral("ok"), 0.4}};
        store->addRound(r);
        const auto versions = store->modelVersions(m_dataset);
        QCOMPARE(versions.size(), size_t(2));
        QCOMPARE(versions[1].parent, v1);
        QCOMPARE(versions[0].metrics.value(QStringLiteral("auroc")).toDouble(), 0.8);
        const auto rounds = store->rounds(m_dataset);
        QCOMPARE(rounds.size(), size_t(1));
        QCOMPARE(rounds[0].queue, r.queue);
        QCOMPARE(rounds[0].modelVersion, v2);
    }

    void registeringAgainKeepsLabelsAndMovesThePath()
    {
        auto store = freshStore();
        store->save(failure());
        store->registerDataset(m_dataset, QStringLiteral("/elsewhere/sample.h5"), QStringLiteral("pi0"),
                               {{QStringLiteral("ok"), 0, QStringLiteral("task"), 10, true}});
        QCOMPARE(store->datasetPath(m_dataset), QStringLiteral("/elsewhere/sample.h5"));
        QCOMPARE(store->trajectories(m_dataset).size(), size_t(3));
        QCOMPARE(store->annotations(m_dataset).size(), size_t(1));
    }

    void missingFolderIsAClearError()
    {
        if (m_postgres)
            QSKIP("SQLite only: a file's folder (see missingServerDatabaseIsAClearError)");
        try {
            LabelStore store(m_dir.filePath(QStringLiteral("no/such/folder/labels.db")));
            QFAIL("should throw");
        } catch (const StoreError &e) {
            QVERIFY(e.text().contains(QStringLiteral("does not exist")));
        }
    }

    void missingServerDatabaseIsAClearError()
    {
        if (!m_postgres)
            QSKIP("PostgreSQL only");
        const QString url = m_server->urlOf(QStringLiteral("no_such_db"));
        try {
            LabelStore store(url);
            QFAIL("should throw");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Io);
            QVERIFY2(e.text().contains(url), qPrintable(e.text()));
            QVERIFY2(e.text().contains(QStringLiteral("no_such_db")), qPrintable(e.text()));
        }
    }

    // Another writer holds the one writer lock longer than the store's busy timeout: the save
    // fails as Busy, names the database, writes nothing and keeps the label for elsewhere.
    void busyWriterTimesOut()
    {
        auto store = freshStore();
        const QString location = store->path();
        LabelStore impatient(location, 200);
        {
            QSqlDatabase holder = rawConnection(location, QStringLiteral("holder"));
            StoreBackend::forLocation(location).beginWrite(holder, location);
            try {
                impatient.save(failure());
                QFAIL("the save should have timed out");
            } catch (const StoreError &e) {
                QCOMPARE(e.kind(), StoreError::Busy);
                QVERIFY2(e.text().contains(location), qPrintable(e.text()));
            }
            StoreBackend::rollback(holder);
        }
        QSqlDatabase::removeDatabase(QStringLiteral("holder"));
        QCOMPARE(impatient.unsaved().size(), size_t(1));
        QVERIFY(store->annotations(m_dataset).empty());
        QCOMPARE(impatient.save(failure()).tDev, 4); // the lock is free again
    }

    // Two threads (a connection each) and a second store write at once: every save lands
    // with its event, none fails with a lock error.
    void concurrentWritersQueue()
    {
        auto store = freshStore();
        LabelStore second(store->path());
        constexpr int kSaves = 20;
        std::atomic<int> errors{0};
        const auto writer = [&](LabelStore *target, const QString &annotator) {
            for (int k = 0; k < kSaves; ++k) {
                Annotation a = failure(k % 10);
                a.annotator = annotator;
                try {
                    target->save(a);
                } catch (const StoreError &e) {
                    qWarning("%s", e.what());
                    ++errors;
                }
            }
        };
        std::thread one(writer, store.get(), QStringLiteral("one"));
        std::thread two(writer, store.get(), QStringLiteral("two"));
        writer(&second, QStringLiteral("three"));
        one.join();
        two.join();
        QCOMPARE(errors.load(), 0);
        QCOMPARE(store->events(m_dataset).size(), size_t(3 * kSaves));
        QCOMPARE(store->annotations(m_dataset).size(), size_t(3));
        QCOMPARE(store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("two"))->tDev, (kSaves - 1) % 10);
    }

    // The server goes away and comes back (an administrator's restart): while it is down a
    // save fails as Io and keeps the label; afterwards the same store reconnects by itself.
    void survivesAServerRestart()
    {
        if (!m_postgres)
            QSKIP("PostgreSQL only");
        auto store = freshStore();
        store->save(failure(3));
        QVERIFY2(m_server->stop(), qPrintable(m_server->error()));
        try {
            store->save(failure(5));
            QFAIL("a save with the server down must fail");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Io);
            QVERIFY2(e.text().contains(store->path()), qPrintable(e.text()));
        }
        QCOMPARE(store->unsaved().size(), size_t(1));
        QVERIFY2(m_server->start(), qPrintable(m_server->error()));
        QCOMPARE(store->find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"))->tDev, 3);
        QCOMPARE(store->save(failure(6)).tDev, 6);
        LabelStore rescue(m_dir.filePath(QStringLiteral("rescue.db")));
        store->saveUnsavedTo(rescue);
        QCOMPARE(rescue.find(m_dataset, QStringLiteral("bad"), QStringLiteral("ann"))->tDev, 5);
    }
};

QTEST_GUILESS_MAIN(TestLabelStore)
#include "tst_labelstore.moc"
