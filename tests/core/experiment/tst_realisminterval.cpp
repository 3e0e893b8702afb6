#include "experiment/realisminterval.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

// The 95 % intervals of the realism report (docs/method.md, "Realism statistics"): the
// t-interval over seeds and the standard bootstrap interval, against values computed by hand.
class TestRealismInterval : public QObject
{
    Q_OBJECT

    // The interval is [low, high] to six decimals, or undefined where low is NaN.
    static void checkInterval(const RealismInterval &i, double low, double high)
    {
        QCOMPARE(i.defined(), !std::isnan(low));
        if (i.defined()) {
            QVERIFY2(std::abs(i.low - low) < 1e-6, qPrintable(QString::number(i.low, 'f', 7)));
            QVERIFY2(std::abs(i.high - high) < 1e-6, qPrintable(QString::number(i.high, 'f', 7)));
        }
    }

private Q_SLOTS:
    void seedInterval_data()
    {
        QTest::addColumn<std::vector<double>>("perSeed");
        QTest::addColumn<double>("lowest");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        const double nan = std::nan("");
        // mean 0.7, s = 0.1, t(0.975, 2) = 4.303: half 4.303 * 0.1 / sqrt(3) = 0.248434.
        QTest::newRow("three seeds") << std::vector<double>{0.6, 0.7, 0.8} << 0.0 << 0.451566 << 0.948434;
        // mean 0.05, s = sqrt(0.05 / 3) = 0.129099, t(0.975, 3) = 3.182: half 3.182 * 0.129099 / 2 = 0.205397.
        QTest::newRow("four gap values") << std::vector<double>{-0.1, 0.1, 0.0, 0.2} << -1.0 << -0.155397 << 0.255397;
        // Two seeds: t(0.975, 1) = 12.706, half 12.706 * 0.141421 / 1.414214 = 1.2706, clipped to [0, 1].
        QTest::newRow("two seeds clipped to an AUROC's range") << std::vector<double>{0.5, 0.7} << 0.0 << 0.0 << 1.0;
        QTest::newRow("undefined seeds left out") << std::vector<double>{0.6, nan, 0.6, 0.6} << 0.0 << 0.6 << 0.6;
        QTest::newRow("one defined seed: no interval") << std::vector<double>{0.6, nan} << 0.0 << nan << nan;
        QTest::newRow("no seed") << std::vector<double>{} << 0.0 << nan << nan;
    }

    void seedInterval()
    {
        QFETCH(std::vector<double>, perSeed);
        QFETCH(double, lowest);
        QFETCH(double, low);
        QFETCH(double, high);
        checkInterval(failurespot::seedInterval(perSeed, lowest, 1.0), low, high);
    }

    void bootstrapInterval_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<std::vector<double>>("resampled");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        const double nan = std::nan("");
        // sd of {0.4, 0.6} = 0.141421, half 1.959964 * 0.141421 = 0.277181.
        QTest::newRow("two resamples") << 0.5 << std::vector<double>{0.4, 0.6} << 0.222819 << 0.777181;
        // Centred on the value, not on the resamples' mean (0.45): the file's own value is always inside.
        QTest::newRow("centred on the value") << 0.6 << std::vector<double>{0.35, 0.55} << 0.322819 << 0.877181;
        // Defined resamples {0.1, 0.3, 0.5}: sd 0.2, half 0.391993; low clipped to 0.
        QTest::newRow("undefined resamples left out, clipped") << 0.3 << std::vector<double>{0.1, nan, 0.3, 0.5} << 0.0 << 0.691993;
        QTest::newRow("every resample equal") << 41.0 << std::vector<double>{41.0, 41.0, 41.0} << 41.0 << 41.0;
        QTest::newRow("one defined resample: no interval") << 0.3 << std::vector<double>{0.3, nan} << nan << nan;
        QTest::newRow("undefined value: no interval") << nan << std::vector<double>{0.3, 0.4} << nan << nan;
    }

    void bootstrapInterval()
    {
        QFETCH(double, value);
        QFETCH(std::vector<double>, resampled);
        QFETCH(double, low);
        QFETCH(double, high);
        checkInterval(failurespot::bootstrapInterval(value, resampled, 0.0, 100.0), low, high);
    }

    void containsIsClosed_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<bool>("inside");
        QTest::newRow("low end") << 0.2 << true;
        QTest::newRow("middle") << 0.3 << true;
        QTest::newRow("high end") << 0.4 << true;
        QTest::newRow("just above") << 0.41 << false;
        QTest::newRow("below") << 0.1 << false;
        QTest::newRow("undefined value") << std::nan("") << false;
    }

    void containsIsClosed()
    {
        QFETCH(double, value);
        QFETCH(bool, inside);
        QCOMPARE((RealismInterval{0.2, 0.4}.contains(value)), inside);
        QVERIFY(!undefinedInterval().contains(value)); // an undefined interval holds nothing
    }
};

QTEST_GUILESS_MAIN(TestRealismInterval)
#include "tst_realisminterval.moc"
