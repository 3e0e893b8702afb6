#include "experiment/realismstatistics.h"

#include <Eigen/QR>
#include <QTest>

#include <cmath>
#include <random>

using namespace failurespot;

// The feature statistics of the realism report (2 task share, 3 effective dimension, 4 lag-1
// autocorrelation) on data whose value is known by construction.
class TestRealismStatistics : public QObject
{
    Q_OBJECT

private:
    // `trajectories` trajectories of T rows each, stacked, filled by `value(trajectory, t, f)`.
    template <typename F>
    static StackedFeatures stacked(int trajectories, int T, int width, F value)
    {
        StackedFeatures s;
        s.rows.resize(trajectories * T, width);
        s.offsets.push_back(0);
        for (int i = 0; i < trajectories; ++i) {
            for (int t = 0; t < T; ++t)
                for (int f = 0; f < width; ++f)
                    s.rows(i * T + t, f) = value(i, t, f);
            s.offsets.push_back((i + 1) * T);
            s.trajectories.push_back(i);
        }
        return s;
    }

private Q_SLOTS:
    void taskIdFeatureExplainsEverything()
    {
        // One feature equal to the task id (with an offset that would ruin a one-pass variance).
        const std::vector<int> tasks = {0, 0, 1, 2, 2, 2};
        const StackedFeatures s = stacked(6, 5, 1, [&](int i, int, int) { return 1000.0f + float(tasks[size_t(i)]); });
        QVERIFY(std::abs(taskVarianceShare(s, tasks) - 1.0) < 1e-9);
    }

    void handComputedShare()
    {
        // Four one-row trajectories: values 0 and 2 (task 0), 1 and 5 (task 1).
        // Pooled mean 2; task means 1 and 3; between = 2 * 1 + 2 * 1 = 4; total = 4 + 1 + 0 + 9 = 14.
        const std::vector<float> x = {0.0f, 1.0f, 2.0f, 5.0f};
        const StackedFeatures s = stacked(4, 1, 1, [&](int i, int, int) { return x[size_t(i)]; });
        QVERIFY(std::abs(taskVarianceShare(s, {0, 1, 0, 1}) - 4.0 / 14.0) < 1e-12);
    }

    void taskIndependentFeaturesShareNothing()
    {
        std::mt19937 rng(3);
        std::normal_distribution<float> noise;
        const StackedFeatures s = stacked(200, 20, 8, [&](int, int, int) { return noise(rng); });
        std::vector<int> tasks;
        for (int i = 0; i < 200; ++i)
            tasks.push_back(i % 10);
        const double share = taskVarianceShare(s, tasks);
        QVERIFY2(share >= 0.0 && share < 0.02, qPrintable(QString::number(share)));
    }

    void constantFeaturesHaveNoShare()
    {
        QVERIFY(std::isnan(taskVarianceShare(stacked(3, 4, 2, [](int, int, int) { return 1.0f; }), {0, 1, 2})));
    }

    void effectiveDimensionOfRankK_data()
    {
        QTest::addColumn<int>("rank");
        QTest::addColumn<int>("perDirection");
        QTest::addColumn<bool>("rotated");
        QTest::addColumn<int>("expected");
        QTest::newRow("rank 1") << 1 << 40 << true << 1;
        QTest::newRow("rank 3") << 3 << 40 << true << 3;
        QTest::newRow("rank 7") << 7 << 40 << true << 7;
        // Along the axes the values are exact in float, so the ten variances are exactly equal.
        QTest::newRow("rank 10: 9 directions are exactly 90 %") << 10 << 40 << false << 9;
        QTest::newRow("rank 3, fewer rows than features (Gram)") << 3 << 10 << true << 3;
    }

    void effectiveDimensionOfRankK()
    {
        QFETCH(int, rank);
        QFETCH(int, perDirection);
        QFETCH(bool, rotated);
        QFETCH(int, expected);
        // k random orthonormal directions in 40 dimensions, each row +-1 along one of them (signs
        // alternating, so each direction has mean 0 and the same variance, and no two covary),
        // plus an offset the centring must remove: every direction is needed while
        // (k-1)/k < 0.9.
        const int width = 40;
        std::mt19937 rng{unsigned(rank)};
        std::normal_distribution<double> normal;
        Eigen::MatrixXd basis(width, rank);
        for (Eigen::Index i = 0; i < basis.size(); ++i)
            basis.data()[i] = normal(rng);
        const Eigen::MatrixXd axes = Eigen::MatrixXd::Identity(width, rank);
        const Eigen::MatrixXd q = rotated ? Eigen::MatrixXd(Eigen::HouseholderQR<Eigen::MatrixXd>(basis).householderQ() * axes) : axes;
        RowMatrixXf x(rank * perDirection, width);
        for (int r = 0; r < x.rows(); ++r)
            x.row(r) = (q.col(r % rank) * ((r / rank) % 2 ? 1.0 : -1.0)).transpose().cast<float>().array() + 5.0f;
        QCOMPARE(effectiveDimension(x), expected);
    }

    void effectiveDimensionWithNoVariance()
    {
        QCOMPARE(effectiveDimension(RowMatrixXf::Constant(10, 4, 2.0f)), 0);
    }

    void handComputedAutocorrelation()
    {
        // x = 1, 3, 2, 4: mean 2.5, centred -1.5, 0.5, -0.5, 1.5;
        // numerator -0.75 - 0.25 - 0.75 = -1.75, denominator 5.
        RowMatrixXf x(4, 1);
        x << 1, 3, 2, 4;
        QVERIFY(std::abs(lag1Autocorrelation(x) - (-0.35)) < 1e-12);
        QVERIFY(std::isnan(lag1Autocorrelation(x.topRows(2))));
        QVERIFY(std::isnan(lag1Autocorrelation(RowMatrixXf::Constant(5, 2, 1.0f))));
    }

    void whiteNoiseIsNotSmooth()
    {
        std::mt19937 rng(5);
        std::normal_distribution<float> noise;
        const TemporalSmoothness s = temporalSmoothness(stacked(21, 400, 4, [&](int, int, int) { return noise(rng); }));
        QCOMPARE(s.trajectories, 21);
        QVERIFY2(std::abs(s.median) < 0.03, qPrintable(QString::number(s.median)));
    }

    void randomWalkIsSmooth()
    {
        std::mt19937 rng(6);
        std::normal_distribution<float> step;
        std::vector<float> position(4, 0.0f);
        const TemporalSmoothness s = temporalSmoothness(stacked(20, 400, 4, [&](int, int t, int f) {
            if (t == 0)
                position[size_t(f)] = 0.0f;
            return position[size_t(f)] += step(rng);
        }));
        QCOMPARE(s.trajectories, 20);
        QVERIFY2(s.median > 0.95, qPrintable(QString::number(s.median)));
    }

    void medianSkipsShortTrajectories()
    {
        // Trajectories of 2 rows have no lag-1 autocorrelation and do not count.
        StackedFeatures s;
        s.rows.resize(9, 1);
        s.rows << 1, 3, 2, 4, 7, 8, 0, 1, 2;
        s.offsets = {0, 4, 6, 9};
        const TemporalSmoothness t = temporalSmoothness(s);
        QCOMPARE(t.trajectories, 2);
        // -0.35 and (0, 1, 2): centred -1, 0, 1, numerator 0, denominator 2 -> 0; median -0.175.
        QVERIFY(std::abs(t.median - (-0.175)) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestRealismStatistics)
#include "tst_realismstatistics.moc"
