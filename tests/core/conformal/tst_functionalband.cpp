#include "conformal/functionalband.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace failurespot;

class TestFunctionalBand : public QObject
{
    Q_OBJECT

private:
    static Eigen::VectorXf curve(std::initializer_list<float> v)
    {
        return Eigen::Map<const Eigen::VectorXf>(v.begin(), Eigen::Index(v.size()));
    }

    // n one-step curves of the constant values 0, 1, ..., n - 1.
    static std::vector<Eigen::VectorXf> constantCurves(int n)
    {
        std::vector<Eigen::VectorXf> curves;
        for (int i = 0; i < n; ++i)
            curves.push_back(curve({float(i)}));
        return curves;
    }

private Q_SLOTS:
    void identicalCurvesGiveTheCurve()
    {
        const std::vector<Eigen::VectorXf> c(6, curve({0.1f, 0.3f, 0.2f}));
        for (BandQuantile q : {BandQuantile::Linear, BandQuantile::Rank}) {
            const ConformalBand b = calibrateBand(c, 0.5, q, 3);
            QCOMPARE(b.h, 0.0); // every R_i = 0
            QVERIFY(std::abs(b.at(1) - 0.3) < 1e-6);
            QCOMPARE(b.y1.size(), size_t(1)); // int(0.3 * 6) = 1
            QCOMPARE(b.y2.size(), size_t(5));
        }
    }

    void padsWithTheLastValue()
    {
        std::vector<Eigen::VectorXf> c(4, curve({0.2f, 0.4f}));
        c[0] = curve({0.2f, 0.4f, 0.4f, 0.4f}); // the others are padded to 4 with 0.4
        const ConformalBand b = calibrateBand(c, 0.5, BandQuantile::Linear, 0, 6);
        QCOMPARE(b.band.size(), 6);
        QVERIFY(std::abs(b.at(5) - 0.4) < 1e-6);
        QVERIFY(std::abs(b.at(100) - 0.4) < 1e-6); // beyond L the last value holds
    }

    void splitIsSeededAndAPartition()
    {
        std::vector<Eigen::VectorXf> c;
        for (int i = 0; i < 10; ++i)
            c.push_back(curve({float(i), float(i)}));
        const ConformalBand a = calibrateBand(c, 0.2, BandQuantile::Linear, 7), b = calibrateBand(c, 0.2, BandQuantile::Linear, 7);
        QCOMPARE(a.y1, b.y1);
        QCOMPARE(a.y1.size(), size_t(3));
        std::vector<int> all = a.y1;
        all.insert(all.end(), a.y2.begin(), a.y2.end());
        std::sort(all.begin(), all.end());
        QCOMPARE(all, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
        // mu is the mean of Y1's (constant) curves.
        double mean = 0;
        for (int i : a.y1)
            mean += i;
        QVERIFY(std::abs(a.mu[0] - mean / 3.0) < 1e-9);
        QVERIFY(calibrateBand(c, 0.2, BandQuantile::Linear, 8).y1 != a.y1 || calibrateBand(c, 0.2, BandQuantile::Linear, 9).y1 != a.y1);
    }

    void alphaMaxModulation()
    {
        // Constant curves 0..9: with alpha = 0.1, k = ceil(4 * 0.9) = 4 > m = 3, so sigma is
        // the largest residual of Y1; with alpha = 0.5, k = 2, the Y1 curve farthest from mu
        // leaves H and sigma can only shrink.
        const std::vector<Eigen::VectorXf> c = constantCurves(10);
        const ConformalBand wide = calibrateBand(c, 0.1, BandQuantile::Linear, 1);
        const ConformalBand narrow = calibrateBand(c, 0.5, BandQuantile::Linear, 1);
        double maxResidual = 0;
        for (int i : wide.y1)
            maxResidual = std::max(maxResidual, std::abs(i - wide.mu[0]));
        QVERIFY(std::abs(wide.sigma[0] - (maxResidual + 1e-8)) < 1e-9);
        QVERIFY(narrow.sigma[0] <= wide.sigma[0]);
        // R_i = (y_i - mu) / sigma, signed.
        for (size_t k = 0; k < wide.y2.size(); ++k)
            QVERIFY(std::abs(wide.scores[Eigen::Index(k)] - (wide.y2[k] - wide.mu[0]) / wide.sigma[0]) < 1e-9);
    }

    void linearAndRankWidths()
    {
        const std::vector<Eigen::VectorXf> c = constantCurves(10);
        const ConformalBand lin = calibrateBand(c, 0.2, BandQuantile::Linear, 1);
        const ConformalBand rank = calibrateBand(c, 0.2, BandQuantile::Rank, 1);
        std::vector<double> r(lin.scores.data(), lin.scores.data() + lin.scores.size());
        QCOMPARE(lin.h, linearQuantile(r, 0.8));
        std::sort(r.begin(), r.end());
        // n2 = 7: rank ceil(8 * 0.8) = 7, the largest R.
        QCOMPARE(rank.h, r[6]);
        // numpy.percentile([1, 2, 3, 4], 80) = 3.4
        QVERIFY(std::abs(linearQuantile({4, 1, 3, 2}, 0.8) - 3.4) < 1e-12);
    }

    void rankBeyondN2IsInfinite()
    {
        const std::vector<Eigen::VectorXf> c = {curve({0.1f}), curve({0.2f}), curve({0.3f}), curve({0.4f})};
        // n2 = 3, alpha = 0.1: rank ceil(4 * 0.9) = 4 > 3.
        const ConformalBand b = calibrateBand(c, 0.1, BandQuantile::Rank, 0);
        QVERIFY(std::isinf(b.h));
        QCOMPARE(b.firstAlarm(curve({1.0f, 1.0f})), -1);
    }

    void tooFewSuccessesIsAClearError()
    {
        const std::vector<Eigen::VectorXf> c = {curve({0.1f}), curve({0.2f}), curve({0.3f})};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, calibrateBand(c, 0.1, BandQuantile::Linear, 0));
    }

    void rankBandCoversFreshSuccesses()
    {
        // Exchangeable curves: a fresh success exceeds the rank band anywhere with probability
        // at most alpha (plus sampling slack).
        std::mt19937 rng(4);
        std::normal_distribution<float> noise(0.0f, 0.05f);
        auto make = [&] {
            Eigen::VectorXf v(30);
            const float level = 0.2f + noise(rng);
            for (int t = 0; t < 30; ++t)
                v[t] = level + 0.1f * std::sin(0.2f * t) + noise(rng);
            return v;
        };
        std::vector<Eigen::VectorXf> calibration;
        // 1000 curves: n2 = 700, so the coverage of one calibration draw varies by about
        // sqrt(alpha (1 - alpha) / n2) <= 0.02 around its mean; the slack below is 3 of those.
        for (int i = 0; i < 1000; ++i)
            calibration.push_back(make());
        for (double alpha : {0.1, 0.3}) {
            const ConformalBand b = calibrateBand(calibration, alpha, BandQuantile::Rank, 2);
            int exceed = 0;
            for (int i = 0; i < 2000; ++i)
                exceed += b.firstAlarm(make()) >= 0;
            int inY2 = 0;
            for (Eigen::Index k = 0; k < b.scores.size(); ++k)
                inY2 += b.scores[k] >= b.h;
            qInfo("alpha %g h %g n2 %d Y2 at or above h %d, fresh exceed %g", alpha, b.h, int(b.scores.size()), inY2, exceed / 2000.0);
            QVERIFY2(exceed / 2000.0 <= alpha + 0.06, qPrintable(QString::number(exceed / 2000.0)));
            QVERIFY(exceed > 0);
        }
    }
};

QTEST_GUILESS_MAIN(TestFunctionalBand)
#include "tst_functionalband.moc"
