#include "eval/auroc.h"
#include "experiment/logpzo.h"

#include <QElapsedTimer>
#include <QTest>

#include <random>

using namespace failurespot;

// The LogpZO baseline: back-propagation, determinism, and separation on synthetic data.
class TestLogpZo : public QObject
{
    Q_OBJECT

private:
    static RowMatrixXf gaussian(int n, int f, float shift, int shifted, std::mt19937 &rng)
    {
        std::normal_distribution<float> normal;
        RowMatrixXf m(n, f);
        for (Eigen::Index i = 0; i < m.size(); ++i)
            m.data()[i] = normal(rng);
        m.leftCols(shifted).array() += shift;
        return m;
    }

    static double loss(LogpZoNetwork &net, const RowMatrixXf &x, const Eigen::VectorXf &tau, const RowMatrixXf &target)
    {
        RowMatrixXf d;
        return flowMatchingLoss(net.velocity(x, tau), target, d);
    }

    // AUROC with the failure rows as positives.
    static double separation(const Eigen::VectorXf &success, const Eigen::VectorXf &failure)
    {
        std::vector<double> scores;
        std::vector<int> labels;
        for (float s : success) {
            scores.push_back(s);
            labels.push_back(0);
        }
        for (float s : failure) {
            scores.push_back(s);
            labels.push_back(1);
        }
        return auroc(scores, labels);
    }

    static LogpZoOptions smallOptions()
    {
        LogpZoOptions o;
        o.hidden = 64;
        o.epochs = 40;
        o.batchRows = 256;
        o.seed = 7;
        return o;
    }

private Q_SLOTS:
    void matchesFiniteDifferences()
    {
        std::mt19937 rng(42);
        LogpZoNetwork net(5, 6);
        net.initialise(rng);
        net.parameters() *= 2.0f; // larger weights exercise the nonlinearities
        const RowMatrixXf x = gaussian(7, 5, 0.0f, 0, rng);
        const RowMatrixXf target = gaussian(7, 5, 0.0f, 0, rng);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        Eigen::VectorXf tau(7);
        for (int r = 0; r < 7; ++r)
            tau[r] = unit(rng);

        RowMatrixXf dV;
        Eigen::VectorXf gradient;
        flowMatchingLoss(net.forward(x, tau), target, dV);
        net.backward(dV, gradient);
        QCOMPARE(gradient.size(), net.parameters().size());
        // SiLU is smooth, so unlike the ReLU detectors no parameter needs skipping at a kink.
        const float eps = 2e-3f;
        double worst = 0.0;
        for (Eigen::Index k = 0; k < net.parameters().size(); ++k) {
            const float keep = net.parameters()[k];
            net.parameters()[k] = keep + eps;
            const double up = loss(net, x, tau, target);
            net.parameters()[k] = keep - eps;
            const double down = loss(net, x, tau, target);
            net.parameters()[k] = keep;
            const double numeric = (up - down) / (2.0 * eps);
            worst = std::max(worst, std::abs(numeric - gradient[k]) / (1e-2 + std::abs(numeric)));
        }
        QVERIFY2(worst < 2e-2, qPrintable(QStringLiteral("worst relative error %1").arg(worst)));
    }

    void deterministicForSeed()
    {
        std::mt19937 rng(1);
        const RowMatrixXf rows = gaussian(600, 8, 0.0f, 0, rng);
        LogpZoOptions o = smallOptions();
        o.epochs = 3;
        LogpZoModel a, b, c;
        QVERIFY(a.fit(rows, o));
        QVERIFY(b.fit(rows, o));
        o.seed = 8;
        QVERIFY(c.fit(rows, o));
        QVERIFY(a.network().parameters() == b.network().parameters());
        QVERIFY(a.score(rows) == b.score(rows));
        QVERIFY(a.network().parameters() != c.network().parameters());
        QCOMPARE(a.lossHistory().size(), size_t(3));
    }

    void cancelStopsFitting()
    {
        std::mt19937 rng(2);
        const RowMatrixXf rows = gaussian(300, 8, 0.0f, 0, rng);
        std::atomic<bool> cancel{true};
        LogpZoOptions o = smallOptions();
        o.cancel = &cancel;
        LogpZoModel m;
        QVERIFY(!m.fit(rows, o));
        QVERIFY(!m.isFitted());
        LogpZoDetector d;
        QVERIFY(!d.fit(rows, rows, o));
        QVERIFY(!d.isFitted());
    }

    void separatesFailures()
    {
        // Successes ~ N(0, I) in 8-D; failures shifted by 2 in three dimensions. The one-step
        // score measures how badly the flow extrapolates off its training rows (see
        // docs/method.md), so its AUROC here is 0.86-0.95 over data and model seeds, whatever
        // the width or epochs; these seeds give 0.94. SAFE's difference is steadier (0.96-0.98).
        std::mt19937 rng(3);
        const RowMatrixXf trainSuccess = gaussian(4000, 8, 0.0f, 0, rng);
        const RowMatrixXf trainFailure = gaussian(1000, 8, 2.0f, 3, rng);
        const RowMatrixXf testSuccess = gaussian(1000, 8, 0.0f, 0, rng);
        const RowMatrixXf testFailure = gaussian(1000, 8, 2.0f, 3, rng);
        const LogpZoOptions o = smallOptions();

        LogpZoDetector failDetect;
        QVERIFY(failDetect.fit(trainSuccess, RowMatrixXf(0, 8), o));
        QVERIFY(!failDetect.usesFailures());
        const Eigen::VectorXf s = failDetect.score(testSuccess), f = failDetect.score(testFailure);
        QCOMPARE(s.size(), testSuccess.rows());
        QVERIFY(s.allFinite() && f.allFinite());
        const double aucFailDetect = separation(s, f);
        qInfo("FAIL-Detect LogpZO AUROC %.3f", aucFailDetect);
        QVERIFY2(aucFailDetect > 0.9, qPrintable(QStringLiteral("AUROC %1").arg(aucFailDetect)));

        LogpZoDetector safe;
        QVERIFY(safe.fit(trainSuccess, trainFailure, o));
        QVERIFY(safe.usesFailures());
        const Eigen::VectorXf s2 = safe.score(testSuccess), f2 = safe.score(testFailure);
        QCOMPARE(f2.size(), testFailure.rows());
        const double aucSafe = separation(s2, f2);
        qInfo("SAFE LogpZO AUROC %.3f", aucSafe);
        QVERIFY2(aucSafe > 0.9, qPrintable(QStringLiteral("AUROC %1").arg(aucSafe)));
    }

    void emptyAndUnfitted()
    {
        LogpZoModel m;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, m.fit(RowMatrixXf(0, 4), LogpZoOptions()));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, m.score(RowMatrixXf::Zero(3, 4)));
    }

    // Not a check: the timing of the size the experiments use (set FS_LOGPZO_TIMING=1).
    void fitTiming()
    {
        if (qEnvironmentVariableIsEmpty("FS_LOGPZO_TIMING"))
            QSKIP("set FS_LOGPZO_TIMING=1 to time 10,000 x 256 rows, 30 epochs (=N: N epochs)");
        std::mt19937 rng(4);
        const RowMatrixXf rows = gaussian(10000, 256, 0.0f, 0, rng);
        LogpZoOptions o;
        o.epochs = std::max(qEnvironmentVariableIntValue("FS_LOGPZO_TIMING"), 1) > 1 ? qEnvironmentVariableIntValue("FS_LOGPZO_TIMING") : 30;
        LogpZoModel m;
        QElapsedTimer timer;
        timer.start();
        QVERIFY(m.fit(rows, o));
        qInfo("fit 10000 x 256, %d epochs: %.2f s (final loss %.4f)", o.epochs, timer.elapsed() / 1000.0, m.lossHistory().back());
        timer.restart();
        const Eigen::VectorXf s = m.score(rows);
        qInfo("score 10000 rows: %.3f s", timer.elapsed() / 1000.0);
        QCOMPARE(s.size(), rows.rows());
    }
};

QTEST_GUILESS_MAIN(TestLogpZo)
#include "tst_logpzo.moc"
