#include "eval/metrics.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

class TestMetrics : public QObject
{
    Q_OBJECT

private:
    static EvaluatedTrajectory make(const char *key, int task, bool failed, int tDev, std::initializer_list<float> p,
                                    std::initializer_list<float> y)
    {
        EvaluatedTrajectory t;
        t.key = QString::fromLatin1(key);
        t.task = task;
        t.failed = failed;
        t.tDev = tDev;
        t.scores = Eigen::Map<const Eigen::VectorXf>(p.begin(), Eigen::Index(p.size()));
        t.labels = Eigen::Map<const Eigen::VectorXf>(y.begin(), Eigen::Index(y.size()));
        return t;
    }
    static ConformalBand constantBand(double value, double alpha)
    {
        ConformalBand b;
        b.alpha = alpha;
        b.band = Eigen::VectorXd::Constant(1, value);
        return b;
    }

private Q_SLOTS:
    void handComputed()
    {
        // Unequal lengths; task 0's shortest rollout is 2 steps.
        const std::vector<EvaluatedTrajectory> t = {
            make("ok", 0, false, -1, {0.1f, 0.2f}, {0, 0}),
            make("bad", 0, true, 2, {0.1f, 0.3f, 0.8f, 0.9f}, {0, 0, 1, 1}),
        };
        const auto minSteps = taskMinimumSteps({{0, 2}, {0, 4}});
        QCOMPARE(minSteps.at(0), 2);
        const ConformalBand band = constantBand(0.25, 0.1);
        const DetectionMetrics m = evaluateDetection(t, minSteps, {band});
        // Timestamps: positives {0.8, 0.9}, negatives {0.1, 0.2, 0.1, 0.3}: perfect.
        QCOMPARE(m.timestampAuroc, 1.0);
        // Before t = 2 every label is 0: undefined, reported as NaN.
        QVERIFY(std::isnan(m.timestampAurocEarly));
        // Trajectory score max over t < 2: ok 0.2, bad 0.3 -> 1.0; full length too.
        QCOMPARE(m.trajectoryAuroc, 1.0);
        QCOMPARE(m.trajectoryAurocFull, 1.0);
        const AlphaMetrics &a = m.perAlpha[0];
        // Alarms at p >= 0.25: bad at t = 1, 2, 3. Timestep TPR 2/2, TNR 3/4.
        QCOMPARE(a.tprTimestep, 1.0);
        QCOMPARE(a.tnrTimestep, 0.75);
        QCOMPARE(a.balancedAccuracy, 0.875);
        QCOMPARE(a.tprTrajectory, 1.0);
        QCOMPARE(a.tnrTrajectory, 1.0);
        QCOMPARE(a.meanDetectedOnset, 0.25);  // tau = 1 of T = 4
        QCOMPARE(a.meanAnnotatedOnset, 0.5);  // t_dev = 2 of 4
    }

    void tiesCountHalf()
    {
        const std::vector<EvaluatedTrajectory> t = {make("a", 0, false, -1, {0.5f, 0.5f}, {0, 0}), make("b", 0, true, 0, {0.5f, 0.5f}, {1, 1})};
        const DetectionMetrics m = evaluateDetection(t, {}, {});
        QCOMPARE(m.timestampAuroc, 0.5);
        QCOMPARE(m.trajectoryAuroc, 0.5);
    }

    void undetectedFailureCountsAsOne()
    {
        const std::vector<EvaluatedTrajectory> t = {make("a", 0, false, -1, {0.1f}, {0}), make("b", 0, true, 1, {0.1f, 0.2f}, {0, 1})};
        const AlphaMetrics a = alarmMetrics(t, constantBand(0.9, 0.5));
        QCOMPARE(a.meanDetectedOnset, 1.0);
        QCOMPARE(a.tprTrajectory, 0.0);
        QCOMPARE(a.tnrTrajectory, 1.0);
    }

    void oneClassIsUndefined()
    {
        // A split without a failure: every AUROC is undefined, NaN (null in JSON), not 0 or 0.5.
        const std::vector<EvaluatedTrajectory> t = {make("a", 0, false, -1, {0.1f, 0.2f}, {0, 0}),
                                                    make("b", 1, false, -1, {0.4f}, {0})};
        const DetectionMetrics m = evaluateDetection(t, {}, {});
        QVERIFY(std::isnan(m.timestampAuroc));
        QVERIFY(std::isnan(m.trajectoryAuroc));
        QVERIFY(std::isnan(m.trajectoryAurocFull));
        const QJsonObject o = metricsToJson(m);
        QVERIFY(o.value(QStringLiteral("trajectory_auroc")).isNull());
        QVERIFY(o.value(QStringLiteral("timestamp_auroc")).isNull());
    }

    void singleFailedTrajectoryTimestampsOnly()
    {
        // One trajectory has both timestamp classes but a single trajectory class: the
        // timestamp AUROC is defined, the trajectory AUROC is not.
        const std::vector<EvaluatedTrajectory> t = {make("bad", 0, true, 1, {0.2f, 0.7f, 0.6f}, {0, 1, 1})};
        const DetectionMetrics m = evaluateDetection(t, {}, {});
        QCOMPARE(m.timestampAuroc, 1.0);
        QVERIFY(std::isnan(m.trajectoryAuroc));
    }

    void lengthMismatchIsAnError()
    {
        const std::vector<EvaluatedTrajectory> t = {make("a", 0, false, -1, {0.1f, 0.2f}, {0})};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, evaluateDetection(t, {}, {}));
    }
};

QTEST_GUILESS_MAIN(TestMetrics)
#include "tst_metrics.moc"
