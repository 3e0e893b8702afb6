#include "experiment/realismcomparison.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

// The verdicts of `realism --against`: the tolerances at their edges, n/a where a side lacks a
// statistic, and the rows that are shown but never compared.
class TestRealismComparison : public QObject
{
    Q_OBJECT

private:
    // Every statistic defined, AUROCs 0.6 on every seed.
    static RealismReport report()
    {
        RealismReport r;
        r.path = QStringLiteral("a.h5");
        r.early.applicable = true;
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            r.early.seen[k].perSeed = {0.6, 0.6};
            r.early.unseen[k].perSeed = {0.6, 0.6};
        }
        r.early.gap.perSeed = {0.0, 0.0};
        r.taskShare = 0.3;
        r.effectiveDimension = 10;
        r.smoothness.median = 0.5;
        r.action.applicable = true;
        r.action.stacAuroc = 0.6;
        r.action.meanRatio = 2.0;
        return r;
    }

    static RealismVerdict verdict(const RealismComparison &c, const char *key)
    {
        for (const auto &[k, v] : c.verdicts)
            if (k == QLatin1String(key))
                return v;
        return RealismVerdict::NotAvailable;
    }

private Q_SLOTS:
    void sameReportIsOkEverywhere()
    {
        const RealismComparison c = compareRealism(report(), report());
        QCOMPARE(c.ok, 13); // 8 early, the gap, 2, 3, 4 and the STAC AUROC
        QCOMPARE(c.off + c.notAvailable, 0);
        // The consistency ratio is shown, never compared.
        for (const auto &[key, v] : c.verdicts)
            QVERIFY(key != QLatin1String("consistency_ratio"));
    }

    void tolerancesAtTheirEdges_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("ok");
        QTest::newRow("AUROC 7 points apart") << QStringLiteral("early.seen.q0.25") << 0.67 << true;
        QTest::newRow("AUROC 8 points apart") << QStringLiteral("early.seen.q0.25") << 0.68 << false;
        QTest::newRow("AUROC 8 points below") << QStringLiteral("early.unseen.q1") << 0.52 << false;
        QTest::newRow("STAC 6 points apart") << QStringLiteral("stac_auroc") << 0.54 << true;
        QTest::newRow("task share 0.1 apart") << QStringLiteral("task_share") << 0.4 << true;
        QTest::newRow("task share 0.11 apart") << QStringLiteral("task_share") << 0.41 << false;
        QTest::newRow("smoothness 0.15 apart") << QStringLiteral("smoothness") << 0.35 << false;
        QTest::newRow("dimension twice") << QStringLiteral("effective_dimension") << 20.0 << true;
        QTest::newRow("dimension half") << QStringLiteral("effective_dimension") << 5.0 << true;
        QTest::newRow("dimension 2.1 times") << QStringLiteral("effective_dimension") << 21.0 << false;
        QTest::newRow("dimension 0 against 10") << QStringLiteral("effective_dimension") << 0.0 << false;
    }

    void tolerancesAtTheirEdges()
    {
        QFETCH(QString, key);
        QFETCH(double, value);
        QFETCH(bool, ok);
        RealismReport real = report();
        if (key.startsWith(QLatin1String("early.seen")))
            real.early.seen[1].perSeed = {value, value};
        else if (key.startsWith(QLatin1String("early.unseen")))
            real.early.unseen[3].perSeed = {value, value};
        else if (key == QLatin1String("stac_auroc"))
            real.action.stacAuroc = value;
        else if (key == QLatin1String("task_share"))
            real.taskShare = value;
        else if (key == QLatin1String("smoothness"))
            real.smoothness.median = value;
        else
            real.effectiveDimension = int(value);
        const RealismComparison c = compareRealism(report(), real);
        QCOMPARE(verdict(c, qPrintable(key)), ok ? RealismVerdict::Ok : RealismVerdict::Off);
        QCOMPARE(c.off, ok ? 0 : 1);
        QCOMPARE(c.offKeys, ok ? QStringList() : QStringList{key});
    }

    void missingStatisticsAreNotCompared()
    {
        RealismReport real = report();
        real.early.applicable = false; // too few tasks
        real.early.reason = QStringLiteral("the protocol needs more than 3 tasks");
        real.action.applicable = false;
        RealismReport file = report();
        file.smoothness.median = std::nan(""); // no trajectory with T >= 3
        const RealismComparison c = compareRealism(file, real);
        QCOMPARE(c.notAvailable, 11); // 8 early, the gap, STAC, smoothness
        QCOMPARE(c.ok, 2);            // task share, dimension
        QCOMPARE(verdict(c, "early.unseen.q0.1"), RealismVerdict::NotAvailable);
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
