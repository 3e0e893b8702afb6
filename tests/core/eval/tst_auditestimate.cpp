#include "eval/auditestimate.h"

#include <QTest>

#include <random>

using namespace failurespot;

// The audit estimates the Model tab shows and the learning curves check: values by hand, and an
// interval that covers the truth about as often as it says.
class TestAuditEstimate : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void wilsonByHand_data()
    {
        QTest::addColumn<int>("successes");
        QTest::addColumn<int>("trials");
        QTest::addColumn<double>("low");
        QTest::addColumn<double>("high");
        // Wilson 95 % intervals (z = 1.96): 8 of 10 -> [0.490, 0.943]; 0 of 5 -> [0, 0.434].
        QTest::newRow("8 of 10") << 8 << 10 << 0.4902 << 0.9433;
        QTest::newRow("none of 5") << 0 << 5 << 0.0 << 0.4345;
        QTest::newRow("all of 20") << 20 << 20 << 0.8389 << 1.0;
    }

    void wilsonByHand()
    {
        QFETCH(int, successes);
        QFETCH(int, trials);
        QFETCH(double, low);
        QFETCH(double, high);
        const Estimate e = wilsonInterval(successes, trials);
        QCOMPARE(e.value, double(successes) / trials);
        QVERIFY2(std::abs(e.low - low) < 5e-4, qPrintable(QString::number(e.low)));
        QVERIFY2(std::abs(e.high - high) < 5e-4, qPrintable(QString::number(e.high)));
        QVERIFY(!wilsonInterval(0, 0).defined());
    }

    void alarmPrecisionAndRecall()
    {
        // Alarms on 4 trajectories, 3 of them failed; 5 failures in all.
        const std::vector<bool> alarmed = {true, true, true, true, false, false, false};
        const std::vector<bool> failed = {true, true, true, false, true, true, false};
        const AlarmQuality q = auditAlarmQuality(alarmed, failed);
        QCOMPARE(q.precision.value, 0.75);
        QCOMPARE(q.precision.n, 4);
        QCOMPARE(q.recall.value, 0.6);
        QCOMPARE(q.recall.n, 5);
    }

    void timestampAurocPoolsTrajectories()
    {
        // Two trajectories: scores 0.1 0.9 on labels 0 1, and 0.2 0.3 on 0 0: pooled AUROC 1.
        std::vector<Eigen::VectorXf> s = {Eigen::Vector2f(0.1f, 0.9f), Eigen::Vector2f(0.2f, 0.3f)};
        std::vector<Eigen::VectorXf> y = {Eigen::Vector2f(0, 1), Eigen::Vector2f(0, 0)};
        const Estimate e = auditTimestampAuroc(s, y);
        QCOMPARE(e.value, 1.0);
        QCOMPARE(e.n, 2);
        // One class only: undefined.
        QVERIFY(!auditTimestampAuroc({s[1]}, {y[1]}).defined());
    }

    void intervalCoversTheTruth_data()
    {
        QTest::addColumn<int>("size");
        QTest::addColumn<int>("failEvery");
        QTest::addColumn<double>("atLeast");
        QTest::newRow("12 audits, a third failing") << 12 << 3 << 0.85;
        QTest::newRow("7 audits, a fifth failing") << 7 << 5 << 0.7;
        QTest::newRow("30 audits, a fifth failing") << 30 << 5 << 0.8;
    }

    void intervalCoversTheTruth()
    {
        QFETCH(int, size);
        QFETCH(int, failEvery);
        QFETCH(double, atLeast);
        // Trajectories whose failing steps score a little higher; the population AUROC is
        // measured on 4,000 of them; 200 audits: the 95 % interval covers it in most (measured:
        // 91 % of 192 with 12 audits, 82 % of 79 with 7, 86 % of 199 with 30; a bootstrap of a
        // few trajectories stays a little narrow, docs/method.md says so).
        std::mt19937 rng(5);
        std::normal_distribution<float> noise;
        auto trajectory = [&](Eigen::VectorXf &score, Eigen::VectorXf &label) {
            const bool failed = rng() % unsigned(failEvery) == 0;
            score.resize(20);
            label.setZero(20);
            for (int t = 0; t < 20; ++t) {
                label[t] = failed && t >= 8;
                score[t] = noise(rng) + 1.0f * label[t];
            }
        };
        std::vector<Eigen::VectorXf> allS(4000), allY(4000);
        for (size_t k = 0; k < allS.size(); ++k)
            trajectory(allS[k], allY[k]);
        const double truth = auditTimestampAuroc(allS, allY, 0, 0).value;
        int covered = 0, defined = 0;
        for (int audit = 0; audit < 200; ++audit) {
            std::vector<Eigen::VectorXf> s(static_cast<size_t>(size)), y(static_cast<size_t>(size));
            for (int k = 0; k < size; ++k)
                trajectory(s[size_t(k)], y[size_t(k)]);
            const Estimate e = auditTimestampAuroc(s, y, unsigned(audit), 500);
            if (!std::isfinite(e.low))
                continue;
            ++defined;
            covered += truth >= e.low && truth <= e.high;
        }
        qInfo("%d audits: interval in %d of 200, covering in %d", size, defined, covered);
        QVERIFY(defined > 20);
        QVERIFY2(covered >= atLeast * defined, qPrintable(QStringLiteral("%1 of %2").arg(covered).arg(defined)));
    }
};

QTEST_GUILESS_MAIN(TestAuditEstimate)
#include "tst_auditestimate.moc"
