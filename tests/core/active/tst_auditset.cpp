#include "outcomeonlyfile.h"

#include "active/auditset.h"
#include "data/rolloutdataset.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace failurespot;

// Audit draws: a hash of (fingerprint, key), so deterministic without a seed, nested across
// shares, close to the share on a large dataset, and a round's places split by the share.
class TestAuditSet : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<RolloutDataset> m_dataset;
    const QString m_fingerprint = QStringLiteral("3f2a9c");

private Q_SLOTS:
    void initTestCase()
    {
        std::vector<testing::OutcomeOnlyTrajectory> runs(400, {4, false, -1});
        m_dataset = openRolloutDataset(testing::writeOutcomeOnlyFile(m_dir.filePath(QStringLiteral("runs.h5")), runs));
    }

    void drawsAreDeterministicAndInTheUnitInterval()
    {
        for (const TrajectoryInfo &t : m_dataset->trajectories()) {
            const double u = auditDraw(m_fingerprint, t.key);
            QVERIFY(u >= 0.0 && u < 1.0);
            QCOMPARE(auditDraw(m_fingerprint, t.key), u);
        }
        // Another dataset (fingerprint) draws another set from the same keys.
        const AuditSet mine = makeAuditSet(*m_dataset, m_fingerprint, 0.2);
        const AuditSet theirs = makeAuditSet(*m_dataset, QStringLiteral("77e1b0"), 0.2);
        QVERIFY(mine.members != theirs.members);
        QCOMPARE(makeAuditSet(*m_dataset, m_fingerprint, 0.2).members, mine.members);
    }

    void setsAreNestedAndPartitionTheDataset_data()
    {
        QTest::addColumn<double>("smaller");
        QTest::addColumn<double>("larger");
        QTest::newRow("10 % in 15 %") << 0.10 << 0.15;
        QTest::newRow("15 % in 50 %") << 0.15 << 0.50;
        QTest::newRow("none in 5 %") << 0.0 << 0.05;
    }

    void setsAreNestedAndPartitionTheDataset()
    {
        QFETCH(double, smaller);
        QFETCH(double, larger);
        const AuditSet a = makeAuditSet(*m_dataset, m_fingerprint, smaller);
        const AuditSet b = makeAuditSet(*m_dataset, m_fingerprint, larger);
        for (int i : a.members)
            QVERIFY(b.contains(i));
        QVERIFY(a.members.size() <= b.members.size());
        // Hash order: the smaller set is the start of the larger one's order.
        QVERIFY(std::equal(a.members.begin(), a.members.end(), b.members.begin()));
        for (const AuditSet *s : {&a, &b}) {
            QCOMPARE(int(s->members.size() + s->others.size()), m_dataset->size());
            for (int i : s->others)
                QVERIFY(!s->contains(i));
            QVERIFY(std::is_sorted(s->others.begin(), s->others.end()));
            for (size_t k = 1; k < s->members.size(); ++k)
                QVERIFY(auditDraw(m_fingerprint, m_dataset->trajectory(s->members[k - 1]).key) <
                        auditDraw(m_fingerprint, m_dataset->trajectory(s->members[k]).key));
        }
    }

    void sizeIsAboutTheShare_data()
    {
        QTest::addColumn<double>("share");
        QTest::newRow("5 %") << 0.05;
        QTest::newRow("20 % (default)") << kDefaultAuditShare;
        QTest::newRow("50 % (most)") << 0.5;
    }

    void sizeIsAboutTheShare()
    {
        QFETCH(double, share);
        const int n = m_dataset->size();
        const int size = int(makeAuditSet(*m_dataset, m_fingerprint, share).members.size());
        // Binomial(n, share): within 4 standard deviations, which a uniform hash meets.
        const double sd = std::sqrt(n * share * (1 - share));
        QVERIFY2(std::abs(size - n * share) <= 4 * sd, qPrintable(QStringLiteral("%1 of %2").arg(size).arg(n)));
    }

    void shareIsClampedToItsRange()
    {
        QCOMPARE(makeAuditSet(*m_dataset, m_fingerprint, 0.9).share, kMaximumAuditShare);
        QCOMPARE(makeAuditSet(*m_dataset, m_fingerprint, -0.1).members.size(), size_t(0));
    }

    void roundPlaces_data()
    {
        QTest::addColumn<double>("share");
        QTest::addColumn<int>("budget");
        QTest::addColumn<int>("places");
        QTest::newRow("15 % of 14") << 0.15 << 14 << 2;
        QTest::newRow("15 % of 6 rounds to 1") << 0.15 << 6 << 1;
        QTest::newRow("at least 1 when the budget is 2") << 0.05 << 2 << 1;
        QTest::newRow("none with a budget of 1") << 0.15 << 1 << 0;
        QTest::newRow("none without a share") << 0.0 << 20 << 0;
        QTest::newRow("half of 9 rounds up") << 0.5 << 9 << 5;
    }

    void roundPlaces()
    {
        QFETCH(double, share);
        QFETCH(int, budget);
        QTEST(auditPlaces(share, budget), "places");
    }
};

QTEST_GUILESS_MAIN(TestAuditSet)
#include "tst_auditset.moc"
