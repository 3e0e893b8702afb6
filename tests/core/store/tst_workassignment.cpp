#include "bothbackendstest.h"
#include "oldschemadatabase.h"
#include "storetestlabels.h"
#include "store/labelstore.h"
#include "store/schemamigrator.h"
#include "store/storebackend.h"
#include "store/storeerror.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <memory>
#include <set>
#include <thread>

using namespace failurespot;

// Team mode's work assignment on both backends: leases (grant, renew, expire, release), the
// agreement overlap where two annotators may work at once, nextForAnnotator's walk of a ranked
// list, the reviewer's queue, and claims racing from several clients.
class TestWorkAssignment : public BothBackendsTest
{
    Q_OBJECT

private:
    const QString m_dataset = QStringLiteral("fp-team");
    static constexpr int kTrajectories = 40;

    // t0 ... t39, length 50; every third rollout failed, the others' outcome is unknown.
    std::unique_ptr<LabelStore> freshStore()
    {
        auto store = std::make_unique<LabelStore>(freshLocation());
        std::vector<TrajectoryRecord> records;
        for (int k = 0; k < kTrajectories; ++k)
            records.push_back({key(k), 0, QStringLiteral("task"), 50, k % 3 == 0 ? std::optional<bool>(false) : std::nullopt});
        store->registerDataset(m_dataset, QStringLiteral("/data/team.h5"), QStringLiteral("pi0"), records);
        return store;
    }

    static QString key(int k) { return QStringLiteral("t%1").arg(k); }

    // The first key (from t0 on) that is, or is not, in the default overlap.
    static QString keyWith(bool overlap)
    {
        for (int k = 0; k < kTrajectories; ++k)
            if (inAgreementOverlap(key(k), kDefaultAgreementFraction) == overlap)
                return key(k);
        qFatal("no key with overlap = %d among t0..t%d", int(overlap), kTrajectories - 1);
    }

    Annotation label(const QString &trajectory, const QString &annotator, Outcome outcome, int tDev,
                     AnnotationStatus status = AnnotationStatus::Labeled) const
    {
        return storeTestLabel(m_dataset, trajectory, annotator, outcome, tDev, outcome == Outcome::Recovered ? tDev + 1 : -1, status);
    }

private Q_SLOTS:
    // A version-2 database with a label opens as version 3: the label is intact, the dataset
    // has the default agreement fraction and its trajectories can be claimed.
    void upgradesAVersionTwoDatabase()
    {
        const UpgradedDatabase u = upgradeOldSchemaDatabase(freshLocation(), 2, QStringLiteral("drop"));
        QVERIFY2(u.error.isEmpty(), qPrintable(u.error));
        QVERIFY(SchemaMigrator::latestVersion() >= 3);
        QCOMPARE(u.old->tDev, 7);
        QCOMPARE(u.old->failureMode, QStringLiteral("drop"));
        LabelStore &store = *u.store;
        QCOMPARE(store.agreementFraction(QStringLiteral("fp")), kDefaultAgreementFraction);
        // demo_0 is finished by "old"; unless it is in the overlap, nobody else gets a place.
        const ClaimResult r = store.claim(QStringLiteral("fp"), QStringLiteral("demo_0"), QStringLiteral("new"));
        QCOMPARE(r.granted, inAgreementOverlap(QStringLiteral("demo_0"), kDefaultAgreementFraction));
        QCOMPARE(r.finishedBy, QStringList{QStringLiteral("old")});
        QVERIFY(store.claim(QStringLiteral("fp"), QStringLiteral("demo_0"), QStringLiteral("old")).granted); // re-editing one's own
    }

    void leaseIsGrantedRenewedAndReleased()
    {
        auto store = freshStore();
        const QString t = keyWith(false);
        const QDateTime before = QDateTime::currentDateTimeUtc();
        const ClaimResult ann = store->claim(m_dataset, t, QStringLiteral("ann"));
        QVERIFY(ann.granted);
        QCOMPARE(ann.capacity, 1);
        QVERIFY(ann.others.empty());
        QVERIFY2(qAbs(before.secsTo(ann.until) - kDefaultLeaseSeconds) <= 5, qPrintable(ann.until.toString(Qt::ISODateWithMs)));

        const ClaimResult bob = store->claim(m_dataset, t, QStringLiteral("bob"));
        QVERIFY(!bob.granted);
        QCOMPARE(bob.heldBy(), QStringLiteral("ann"));
        QCOMPARE(bob.heldUntil(), ann.until);

        const ClaimResult renewed = store->claim(m_dataset, t, QStringLiteral("ann"), 3600);
        QVERIFY(renewed.granted);
        QVERIFY(renewed.until > ann.until);
        QCOMPARE(renewed.since, ann.since); // still the same piece of work

        const std::vector<Claim> live = store->claims(m_dataset);
        QCOMPARE(live.size(), size_t(1));
        QCOMPARE(live.front().trajectory, t);
        QCOMPARE(live.front().annotator, QStringLiteral("ann"));
        QCOMPARE(live.front().expires, renewed.until);

        QVERIFY(!store->release(m_dataset, t, QStringLiteral("bob"))); // not bob's to release
        QVERIFY(store->release(m_dataset, t, QStringLiteral("ann")));
        QVERIFY(store->claims(m_dataset).empty());
        QVERIFY(store->claim(m_dataset, t, QStringLiteral("bob")).granted);
        QVERIFY_THROWS_EXCEPTION(StoreError, store->claim(m_dataset, QStringLiteral("no-such"), QStringLiteral("bob")));
    }

    void expiredLeaseIsFreeForAnyone()
    {
        auto store = freshStore();
        const QString t = keyWith(false);
        QVERIFY(store->claim(m_dataset, t, QStringLiteral("ann"), 1).granted);
        QVERIFY(!store->claim(m_dataset, t, QStringLiteral("bob")).granted);
        QTest::qSleep(1200); // ann stops renewing
        const ClaimResult bob = store->claim(m_dataset, t, QStringLiteral("bob"));
        QVERIFY(bob.granted);
        QVERIFY(bob.others.empty());
        const std::vector<Claim> live = store->claims(m_dataset);
        QCOMPARE(live.size(), size_t(1));
        QCOMPARE(live.front().annotator, QStringLiteral("bob"));
    }

    // In the overlap two annotators may hold a trajectory, a third may not; a finished label
    // keeps its place after the lease ends.
    void overlapAdmitsTwoAnnotators()
    {
        auto store = freshStore();
        const QString t = keyWith(true);
        QVERIFY(store->claim(m_dataset, t, QStringLiteral("ann")).granted);
        const ClaimResult bob = store->claim(m_dataset, t, QStringLiteral("bob"));
        QVERIFY(bob.granted);
        QCOMPARE(bob.capacity, 2);
        QCOMPARE(bob.heldBy(), QStringLiteral("ann"));
        const ClaimResult carol = store->claim(m_dataset, t, QStringLiteral("carol"));
        QVERIFY(!carol.granted);
        QCOMPARE(carol.others.size(), size_t(2));

        store->save(label(t, QStringLiteral("ann"), Outcome::Failure, 3));
        QCOMPARE(store->claims(m_dataset).size(), size_t(1)); // saving ended ann's lease
        const ClaimResult again = store->claim(m_dataset, t, QStringLiteral("carol"));
        QVERIFY(!again.granted);
        QCOMPARE(again.finishedBy, QStringList{QStringLiteral("ann")});
        QCOMPARE(again.heldBy(), QStringLiteral("bob"));
        QVERIFY(store->release(m_dataset, t, QStringLiteral("bob")));
        QVERIFY(store->claim(m_dataset, t, QStringLiteral("carol")).granted);
    }

    void overlapIsDeterministic()
    {
        // Pinned: a different hash would make two versions of the workbench disagree.
        QStringList in;
        for (int k = 0; k < 100; ++k)
            if (inAgreementOverlap(QStringLiteral("traj-%1").arg(k), 0.10))
                in << QString::number(k);
        // Reproduced independently in Python from the description in workassignment.h.
        QCOMPARE(in.join(u','), QStringLiteral("4,7,14,19,27,28,35,37,38,41,42,48,52,66,75,84,86"));
        int count = 0;
        for (int k = 0; k < 20000; ++k) {
            const QString key = QStringLiteral("demo_%1").arg(k);
            const bool small = inAgreementOverlap(key, 0.05), usual = inAgreementOverlap(key, 0.10);
            QVERIFY(!small || usual); // a larger fraction only adds trajectories
            count += usual;
        }
        QVERIFY2(count > 1800 && count < 2200, qPrintable(QString::number(count)));
        QVERIFY(!inAgreementOverlap(QStringLiteral("demo_1"), 0.0));
        QVERIFY(inAgreementOverlap(QStringLiteral("demo_1"), 1.0));
    }

    void agreementFractionIsPerDataset()
    {
        auto store = freshStore();
        store->registerDataset(QStringLiteral("other"), QStringLiteral("/o.h5"), QString(), {{QStringLiteral("x"), 0, QString(), 5, false}});
        store->setAgreementFraction(m_dataset, 0.25);
        LabelStore second(store->path());
        QCOMPARE(second.agreementFraction(m_dataset), 0.25);
        QCOMPARE(second.agreementFraction(QStringLiteral("other")), kDefaultAgreementFraction);
        try {
            store->setAgreementFraction(m_dataset, 1.5);
            QFAIL("a fraction above 1 must be refused");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Validation);
        }
        store->setAgreementFraction(m_dataset, 1.0); // every trajectory admits two
        QVERIFY(store->claim(m_dataset, key(1), QStringLiteral("ann")).granted);
        QVERIFY(store->claim(m_dataset, key(1), QStringLiteral("bob")).granted);
    }

    void nextFollowsTheRankedOrder()
    {
        auto store = freshStore();
        store->setAgreementFraction(m_dataset, 0.0);
        const QStringList ranked{key(5), QStringLiteral("not-in-dataset"), key(2), key(7), key(1)};
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(5));
        // ann asks again without finishing: the same one, lease renewed.
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(5));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("bob"), ranked)->trajectory, key(2));
        store->save(label(key(5), QStringLiteral("ann"), Outcome::Failure, 4));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(7));
        // ann skips t7: it stays open for others, not for ann.
        Annotation skip;
        skip.dataset = m_dataset;
        skip.trajectory = key(7);
        skip.annotator = QStringLiteral("ann");
        skip.status = AnnotationStatus::Skipped;
        store->save(skip);
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(1));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("carol"), ranked)->trajectory, key(7));
        store->save(label(key(1), QStringLiteral("ann"), Outcome::Recovered, 2));
        QVERIFY(!store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)); // nothing left
        // An undo reopens t1 for ann (the search must not remember it as done).
        QCOMPARE(store->undo(QStringLiteral("ann"))->trajectory, key(1));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(1));
    }

    void nextHonoursTheOverlap()
    {
        auto store = freshStore();
        store->setAgreementFraction(m_dataset, 1.0);
        const QStringList ranked{key(4), key(8)};
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("ann"), ranked)->trajectory, key(4));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("bob"), ranked)->trajectory, key(4));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("carol"), ranked)->trajectory, key(8));
        store->save(label(key(4), QStringLiteral("ann"), Outcome::Recovered, 1));
        store->save(label(key(4), QStringLiteral("bob"), Outcome::CleanSuccess, -1));
        QCOMPARE(store->nextForAnnotator(m_dataset, QStringLiteral("dave"), ranked)->trajectory, key(8));
        QVERIFY(!store->nextForAnnotator(m_dataset, QStringLiteral("erin"), ranked));
    }

    // Four clients (their own store and connection each) race for the same places: every
    // trajectory is granted to exactly as many annotators as it has places.
    void concurrentClaimsAreRaceFree()
    {
        auto store = freshStore();
        store->setAgreementFraction(m_dataset, 0.0);
        QStringList ranked; // all but the last trajectory, which the clients claim directly
        for (int k = 0; k < kTrajectories - 1; ++k)
            ranked << key(k);
        constexpr int kClients = 4, kEach = 8;
        std::vector<std::vector<QString>> got(kClients);
        std::atomic<int> errors{0};
        std::vector<std::thread> threads;
        for (int c = 0; c < kClients; ++c) {
            threads.emplace_back([&, c] {
                try {
                    LabelStore mine(store->path());
                    const QString who = QStringLiteral("client%1").arg(c);
                    for (int k = 0; k < kEach; ++k) {
                        const std::optional<Claim> next = mine.nextForAnnotator(m_dataset, who, ranked);
                        if (next) {
                            got[size_t(c)].push_back(next->trajectory);
                            mine.save(label(next->trajectory, who, Outcome::Failure, 1));
                        }
                        if (mine.claim(m_dataset, key(kTrajectories - 1), who).granted) // all fight over one
                            got[size_t(c)].push_back(QStringLiteral("last"));
                    }
                } catch (const StoreError &e) {
                    qWarning("%s", e.what());
                    ++errors;
                }
            });
        }
        for (std::thread &t : threads)
            t.join();
        QCOMPARE(errors.load(), 0);
        std::multiset<QString> all;
        int lastHolders = 0;
        for (const auto &list : got) {
            const bool heldLast = std::find(list.begin(), list.end(), QStringLiteral("last")) != list.end();
            lastHolders += heldLast;
            for (const QString &k : list)
                if (k != QStringLiteral("last"))
                    all.insert(k);
        }
        QCOMPARE(lastHolders, 1);
        QCOMPARE(all.size(), size_t(kClients * kEach));
        for (const QString &k : all)
            QVERIFY2(all.count(k) == 1, qPrintable(QStringLiteral("%1 went to two clients").arg(k)));
        QCOMPARE(store->annotations(m_dataset).size(), size_t(kClients * kEach));
    }

    void reviewQueueOrdersFlagsAndDisagreements()
    {
        auto store = freshStore();
        store->setAgreementFraction(m_dataset, 1.0);
        // t1: agree (t_dev 10 vs 12); t2: t_dev 10 vs 20; t4: outcome differs; t5: flagged;
        // t7: t_dev 10 vs 16; t8 labeled once.
        store->save(label(key(1), QStringLiteral("ann"), Outcome::Recovered, 10));
        store->save(label(key(1), QStringLiteral("bob"), Outcome::Recovered, 12));
        store->save(label(key(2), QStringLiteral("ann"), Outcome::Recovered, 10));
        store->save(label(key(2), QStringLiteral("bob"), Outcome::Recovered, 20));
        store->save(label(key(4), QStringLiteral("ann"), Outcome::Recovered, 10));
        store->save(label(key(4), QStringLiteral("bob"), Outcome::CleanSuccess, -1));
        store->save(label(key(5), QStringLiteral("ann"), Outcome::Recovered, 3, AnnotationStatus::NeedsReview));
        store->save(label(key(7), QStringLiteral("ann"), Outcome::Recovered, 10));
        store->save(label(key(7), QStringLiteral("bob"), Outcome::Recovered, 16));
        store->save(label(key(8), QStringLiteral("ann"), Outcome::Recovered, 10));
        const std::vector<ReviewItem> queue = store->reviewQueue(m_dataset);
        QStringList order;
        for (const ReviewItem &item : queue)
            order << item.trajectory;
        QCOMPARE(order, (QStringList{key(5), key(4), key(2), key(7)}));
        QVERIFY(queue[0].needsReview);
        QVERIFY(queue[1].outcomeDiffers);
        QCOMPARE(queue[2].tDevGap, 10);
        QCOMPARE(queue[3].tDevGap, 6);
        QCOMPARE(queue[3].labels.size(), size_t(2));
    }
};

QTEST_GUILESS_MAIN(TestWorkAssignment)
#include "tst_workassignment.moc"
