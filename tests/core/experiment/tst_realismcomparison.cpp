#include "experiment/experimentsplit.h"
#include "experiment/realismcomparison.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

Q_DECLARE_METATYPE(failurespot::RealismVerdict)
Q_DECLARE_METATYPE(failurespot::RealismEntry)

// The rows of the realism report (intervals, replicates pooled, statistics that do not apply)
// and the verdicts of `realism --against`: consistent when either value lies in the other's
// interval.
class TestRealismComparison : public QObject
{
    Q_OBJECT

private:
    // Every statistic defined; AUROCs 0.6 and 0.7 on the two seeds; two resamples of 2-6.
    static RealismReport report()
    {
        RealismReport r;
        r.path = QStringLiteral("a.h5");
        r.featureDim = 64;
        r.early.applicable = true;
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            r.early.seen[k].perSeed = {0.6, 0.7};
            r.early.unseen[k].perSeed = {0.6, 0.7};
        }
        r.early.gap.perSeed = {0.0, 0.1};
        r.taskShare = 0.3;
        r.effectiveDimension = 10;
        r.smoothness.median = 0.5;
        r.action.applicable = true;
        r.action.stacAuroc = 0.6;
        r.action.meanRatio = 2.0;
        r.resamples.unit = QStringLiteral("tasks");
        r.resamples.units = 10;
        r.resamples.values = {{0.2, 9.0, 0.45, 0.55, 1.5}, {0.4, 11.0, 0.55, 0.65, 2.5}};
        return r;
    }

    static const RealismEntry &row(const std::vector<RealismEntry> &rows, const char *key)
    {
        for (const RealismEntry &e : rows)
            if (e.key == QLatin1String(key))
                return e;
        qFatal("no row %s", key);
    }

    static RealismEntry entry(double value, double low, double high)
    {
        RealismEntry e;
        e.value = value;
        e.interval = {low, high};
        return e;
    }

private Q_SLOTS:
    void sameReportIsConsistentEverywhere()
    {
        const RealismComparison c = compareRealism(report(), report());
        QCOMPARE(c.consistent, 14); // 8 early, the gap, 2, 3, 4, the STAC AUROC and the consistency ratio
        QCOMPARE(c.inconsistent + c.notAvailable, 0);
        for (const RealismChecks &checks : c.checks)
            QVERIFY(checks.realInFile && checks.fileInReal);
    }

    void verdictByIntervals_data()
    {
        QTest::addColumn<RealismEntry>("file");
        QTest::addColumn<RealismEntry>("real");
        QTest::addColumn<RealismVerdict>("verdict");
        QTest::addColumn<QString>("checks");
        QTest::newRow("each inside the other") << entry(0.6, 0.5, 0.7) << entry(0.65, 0.55, 0.75) << RealismVerdict::Consistent
                                               << QStringLiteral("both");
        QTest::newRow("real inside the file's wide interval only")
            << entry(0.6, 0.4, 0.8) << entry(0.75, 0.72, 0.78) << RealismVerdict::Consistent << QStringLiteral("real in file");
        QTest::newRow("file inside the real's wide interval only")
            << entry(0.75, 0.72, 0.78) << entry(0.6, 0.4, 0.8) << RealismVerdict::Consistent << QStringLiteral("file in real");
        QTest::newRow("apart") << entry(0.6, 0.55, 0.65) << entry(0.8, 0.75, 0.85) << RealismVerdict::Inconsistent << QStringLiteral("neither");
        QTest::newRow("real on the file's high end") << entry(0.6, 0.55, 0.65) << entry(0.65, 0.64, 0.66) << RealismVerdict::Consistent
                                                     << QStringLiteral("real in file");
        QTest::newRow("no file interval, file inside the real's")
            << entry(0.6, std::nan(""), std::nan("")) << entry(0.65, 0.5, 0.8) << RealismVerdict::Consistent << QStringLiteral("file in real");
        QTest::newRow("no file interval, outside the real's")
            << entry(0.6, std::nan(""), std::nan("")) << entry(0.75, 0.7, 0.8) << RealismVerdict::Inconsistent << QStringLiteral("neither");
        QTest::newRow("no interval on either side") << entry(0.6, std::nan(""), std::nan("")) << entry(0.6, std::nan(""), std::nan(""))
                                                    << RealismVerdict::NotAvailable << QStringLiteral("n/a");
        QTest::newRow("real undefined") << entry(0.6, 0.5, 0.7) << entry(std::nan(""), 0.5, 0.7) << RealismVerdict::NotAvailable
                                        << QStringLiteral("n/a");
        RealismEntry absent = entry(0.6, 0.5, 0.7);
        absent.applicable = false;
        QTest::newRow("file not applicable") << absent << entry(0.6, 0.5, 0.7) << RealismVerdict::NotAvailable << QStringLiteral("n/a");
    }

    void verdictByIntervals()
    {
        QFETCH(RealismEntry, file);
        QFETCH(RealismEntry, real);
        QFETCH(RealismVerdict, verdict);
        QFETCH(QString, checks);
        RealismChecks c;
        QCOMPARE(compareRealismEntry(file, real, &c), verdict);
        QCOMPARE(realismChecksName(verdict, c), checks);
    }

    void comparisonCountsAndNamesTheInconsistent()
    {
        // The real's task share 0.9 lies outside the file's 0.3 +- 0.277 and 0.3 outside the
        // real's (the same spread around 0.9): the one inconsistent row.
        RealismReport real = report();
        real.taskShare = 0.9;
        const RealismComparison c = compareRealism(report(), real);
        QCOMPARE(c.inconsistent, 1);
        QCOMPARE(c.inconsistentKeys, QStringList{QStringLiteral("task_share")});
        QCOMPARE(c.consistent, 13);
    }

    void rowsCarryTheirIntervals()
    {
        const std::vector<RealismEntry> rows = realismEntries(report());
        // Seeds {0.6, 0.7}: mean 0.65, half 12.706 * 0.0707107 / 1.414214 = 0.6353; the high end clipped to 1.
        const RealismEntry &early = row(rows, "early.seen.q0.1");
        QVERIFY(std::abs(early.value - 0.65) < 1e-12);
        QVERIFY2(std::abs(early.interval.low - 0.0147) < 1e-9, qPrintable(QString::number(early.interval.low)));
        QCOMPARE(early.interval.high, 1.0);
        QCOMPARE(early.intervalRule, QStringLiteral("t over 2 seeds"));
        // Resampled {0.2, 0.4}: sd 0.141421, half 0.277181 about the file's 0.3.
        const RealismEntry &share = row(rows, "task_share");
        QVERIFY(std::abs(share.interval.low - 0.022819) < 1e-6 && std::abs(share.interval.high - 0.577181) < 1e-6);
        QCOMPARE(share.intervalRule, QStringLiteral("bootstrap over 10 tasks (2 resamples)"));
        // Resampled {9, 11}: sd 1.414214, half 2.771808 about 10.
        const RealismEntry &dimension = row(rows, "effective_dimension");
        QVERIFY(std::abs(dimension.interval.low - 7.228192) < 1e-6 && std::abs(dimension.interval.high - 12.771808) < 1e-6);
    }

    void replicatesPool()
    {
        RealismReport a = report(), b = report();
        b.path = QStringLiteral("b.h5");
        b.early.seen[0].perSeed = {0.8, 0.9};
        b.taskShare = 0.5;
        b.effectiveDimension = 11;
        b.resamples.values = {{0.4, 10.0, 0.45, 0.55, 1.5}, {0.6, 12.0, 0.55, 0.65, 2.5}};
        const std::vector<RealismEntry> rows = realismEntries(RealismSource{QStringLiteral("a+b"), {a, b}});
        // Seeds {0.6, 0.7, 0.8, 0.9}: mean 0.75, s 0.129099, t(0.975, 3) = 3.182: half 0.205397.
        const RealismEntry &early = row(rows, "early.seen.q0.1");
        QCOMPARE(early.definedSeeds, 4);
        QVERIFY(std::abs(early.value - 0.75) < 1e-12);
        QVERIFY(std::abs(early.interval.low - 0.544603) < 1e-6 && std::abs(early.interval.high - 0.955397) < 1e-6);
        QCOMPARE(early.intervalRule, QStringLiteral("t over 4 seeds"));
        // The mean of 0.3 and 0.5; resample b the mean of the replicates' resample b: {0.3, 0.5},
        // sd 0.141421, half 0.277181.
        const RealismEntry &share = row(rows, "task_share");
        QVERIFY(std::abs(share.value - 0.4) < 1e-12);
        QVERIFY(std::abs(share.interval.low - 0.122819) < 1e-6 && std::abs(share.interval.high - 0.677181) < 1e-6);
        QCOMPARE(row(rows, "effective_dimension").value, 10.5);
    }

    void oneTaskHasNoUnseenRows()
    {
        RealismReport r = report();
        r.early.singleTask = true;
        for (SeededValue &v : r.early.unseen)
            v.perSeed.clear();
        r.early.gap.perSeed.clear();
        const std::vector<RealismEntry> rows = realismEntries(r);
        QVERIFY(row(rows, "early.seen.q1").applicable);
        for (const char *key : {"early.unseen.q0.1", "early.unseen.q1", "gap"}) {
            QVERIFY2(!row(rows, key).applicable, key);
            QCOMPARE(row(rows, key).reason, QString::fromLatin1(kNotApplicableUnseen));
        }
        const RealismComparison c = compareRealism(r, report());
        QCOMPARE(c.notAvailable, 5);
        QCOMPARE(c.consistent, 9);
    }

    void missingStatisticsAreNotCompared()
    {
        RealismReport real = report();
        real.early.applicable = false; // seeds = 0
        real.early.reason = QStringLiteral("not computed (no SAFE-MLP seeds asked for)");
        real.action.applicable = false;
        RealismReport file = report();
        file.smoothness.median = std::nan(""); // no trajectory with T >= 3
        const RealismComparison c = compareRealism(file, real);
        QCOMPARE(c.notAvailable, 12); // 8 early, the gap, STAC, the ratio, smoothness
        QCOMPARE(c.consistent, 2);    // task share, dimension
        QCOMPARE(c.verdicts.front().second, RealismVerdict::NotAvailable);
        const std::vector<RealismEntry> rows = realismEntries(real);
        QVERIFY(!rows.front().applicable);
        QCOMPARE(rows.front().reason, real.early.reason);
    }

    void seedMeansSkipUndefinedSeeds()
    {
        RealismReport r = report();
        r.early.seen[0].perSeed = {0.5, std::nan(""), 0.7};
        const RealismEntry first = realismEntries(r).front();
        QCOMPARE(first.key, QStringLiteral("early.seen.q0.1"));
        QCOMPARE(first.definedSeeds, 2);
        QVERIFY(std::abs(first.value - 0.6) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestRealismComparison)
#include "tst_realismcomparison.moc"
