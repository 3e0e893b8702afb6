#include "signals/weaksupervision.h"

#include <QTest>

#include <random>

using namespace failurespot;

class TestWeakSupervision : public QObject
{
    Q_OBJECT

private:
    static ActionSignals constantSignals(int T, float c, float r)
    {
        ActionSignals s;
        s.consistency = Eigen::VectorXf::Constant(T, c);
        s.magnitude = Eigen::VectorXf::Constant(T, r);
        s.execMagnitude = Eigen::VectorXf::Constant(T, r);
        return s;
    }

private Q_SLOTS:
    void percentileMatchesNumpy_data()
    {
        QTest::addColumn<std::vector<float>>("values");
        QTest::addColumn<double>("q");
        QTest::addColumn<double>("expected");
        // numpy.percentile([1, 2, 3, 4], 1) = 1.03, (.., 99) = 3.97, (.., 50) = 2.5
        QTest::newRow("p1") << std::vector<float>{4, 1, 3, 2} << 1.0 << 1.03;
        QTest::newRow("p99") << std::vector<float>{4, 1, 3, 2} << 99.0 << 3.97;
        QTest::newRow("median") << std::vector<float>{4, 1, 3, 2} << 50.0 << 2.5;
        QTest::newRow("single") << std::vector<float>{7} << 99.0 << 7.0;
        QTest::newRow("ties") << std::vector<float>{5, 5, 5, 1} << 1.0 << 1.12;
    }
    void percentileMatchesNumpy()
    {
        QFETCH(std::vector<float>, values);
        QFETCH(double, q);
        QFETCH(double, expected);
        QVERIFY2(std::abs(percentile(values, q) - expected) < 1e-6, qPrintable(QString::number(percentile(values, q))));
    }

    void stagnationGetsANegativeMagnitudeWeight()
    {
        // Failures here are stagnation: small magnitudes, same consistency. The rule must find
        // negative etas from trajectory outcomes alone.
        std::vector<ActionSignals> training;
        std::vector<int> failed;
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> jitter(-0.05f, 0.05f);
        for (int i = 0; i < 20; ++i) {
            const bool fail = i % 2;
            training.push_back(constantSignals(10, 0.5f + jitter(rng), (fail ? 0.1f : 1.0f) + jitter(rng)));
            failed.push_back(fail);
        }
        const WeakSupervision model = fitWeakSupervision(training, failed);
        QVERIFY(model.weights.eta1 + model.weights.eta2 < 0.0f);
        QCOMPARE(model.separability, 1.0);
        for (size_t i = 0; i < training.size(); ++i) {
            const Eigen::VectorXf p = pseudoLabels(training[i], model);
            QVERIFY(p.minCoeff() >= 0.0f && p.maxCoeff() <= 1.0f);
        }
        // A failure scores higher than a success.
        QVERIFY(pseudoLabels(training[1], model).mean() > pseudoLabels(training[0], model).mean());
    }

    void userEtasAreKeptAndPercentilesUseTrainingOnly()
    {
        std::vector<ActionSignals> training = {constantSignals(5, 1.0f, 0.0f), constantSignals(5, 3.0f, 0.0f)};
        WeakSupervisionOptions options;
        options.eta1 = 0.25f;
        options.eta2 = -0.5f;
        const WeakSupervision model = fitWeakSupervision(training, {0, 1}, options);
        QCOMPARE(model.weights.eta1, 0.25f);
        QCOMPARE(model.weights.eta2, -0.5f);
        // s = 2c for these: values 2 (x5) and 6 (x5); numpy.percentile(.., 1) = 2, (.., 99) = 6
        QCOMPARE(model.sLow, 2.0);
        QCOMPARE(model.sHigh, 6.0);
        // An unseen trajectory beyond the training range is clipped to 1.
        QCOMPARE(pseudoLabels(constantSignals(3, 10.0f, 0.0f), model)[0], 1.0f);
    }

    void withoutOutcomesTheEtasAreZero()
    {
        const WeakSupervision model = fitWeakSupervision({constantSignals(4, 1.0f, 2.0f)}, {-1});
        QCOMPARE(model.weights.eta1, 0.0f);
        QCOMPARE(model.weights.eta2, 0.0f);
    }
};

QTEST_GUILESS_MAIN(TestWeakSupervision)
#include "tst_weaksupervision.moc"
