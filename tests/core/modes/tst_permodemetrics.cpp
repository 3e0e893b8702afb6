#include "modes/permodemetrics.h"

#include <QJsonObject>
#include <QTest>

#include <cmath>

using namespace failurespot;

namespace {

EvaluatedTrajectory trajectory(const std::vector<float> &scores, int tDev)
{
    EvaluatedTrajectory t;
    t.failed = tDev >= 0;
    t.tDev = tDev;
    t.scores = Eigen::Map<const Eigen::VectorXf>(scores.data(), Eigen::Index(scores.size()));
    t.labels = Eigen::VectorXf::Zero(t.scores.size());
    if (tDev >= 0)
        t.labels.tail(t.scores.size() - tDev).setOnes();
    return t;
}

// Alarm whenever p_t >= 0.5.
ConformalBand constantBand()
{
    ConformalBand band;
    band.h = 1.0;
    band.band = Eigen::VectorXd::Constant(8, 0.5);
    return band;
}

const ModeMetrics *find(const std::vector<ModeMetrics> &all, const QString &mode)
{
    for (const ModeMetrics &m : all)
        if (m.mode == mode)
            return &m;
    return nullptr;
}

} // namespace

class TestPerModeMetrics : public QObject
{
    Q_OBJECT

    std::vector<EvaluatedTrajectory> m_trajectories;
    std::vector<QString> m_modes;

private Q_SLOTS:
    void initTestCase()
    {
        const QString stagnation = QStringLiteral("stagnation");
        auto add = [&](const EvaluatedTrajectory &t, const QString &mode) {
            m_trajectories.push_back(t);
            m_modes.push_back(mode);
        };
        // Successes, marked both ways; the 0.6 is a false alarm that per-mode metrics ignore.
        add(trajectory({0.1f, 0.25f, 0.4f}, -1), QStringLiteral("none"));
        add(trajectory({0.15f, 0.6f}, -1), QString());
        // Stagnation: alarms at 6 (t_dev 4, T 10) and 13 (t_dev 5, T 20), one never.
        std::vector<float> a(10, 0.1f), b(20, 0.1f), c(12, 0.3f);
        for (size_t t = 6; t < a.size(); ++t)
            a[t] = 0.7f;
        for (size_t t = 13; t < b.size(); ++t)
            b[t] = 0.8f;
        add(trajectory(a, 4), stagnation);
        add(trajectory(b, 5), stagnation);
        add(trajectory(c, 2), stagnation);
        // Drop: T 4, t_dev 2, alarm at 3.
        add(trajectory({0.1f, 0.3f, 0.2f, 0.9f}, 2), QStringLiteral("drop"));
        // Swinging: an alarm at 1, before its onset at 3.
        add(trajectory({0.1f, 0.7f, 0.1f, 0.8f, 0.8f, 0.8f}, 3), QStringLiteral("swinging"));
        // Repeated grasp: never detected.
        add(trajectory({0.2f, 0.2f, 0.3f}, 1), QStringLiteral("repeated-grasp"));
    }

    void sortedByMode()
    {
        const std::vector<ModeMetrics> all = perModeMetrics(m_trajectories, m_modes, constantBand());
        QCOMPARE(int(all.size()), 4);
        QCOMPARE(all[0].mode, QStringLiteral("drop"));
        QCOMPARE(all[1].mode, QStringLiteral("repeated-grasp"));
        QCOMPARE(all[2].mode, QStringLiteral("stagnation"));
        QCOMPARE(all[3].mode, QStringLiteral("swinging"));
    }

    void countsRatesAndDelays_data()
    {
        QTest::addColumn<QString>("mode");
        QTest::addColumn<int>("count");
        QTest::addColumn<int>("detected");
        QTest::addColumn<double>("delay");      // NaN: none detected
        QTest::addColumn<double>("normalised");
        // Delays 2 (2/10) and 8 (8/20): medians 5 and 0.3.
        QTest::newRow("stagnation") << QStringLiteral("stagnation") << 3 << 2 << 5.0 << 0.3;
        QTest::newRow("drop") << QStringLiteral("drop") << 1 << 1 << 1.0 << 0.25;
        QTest::newRow("early alarm is negative") << QStringLiteral("swinging") << 1 << 1 << -2.0 << -2.0 / 6.0;
        QTest::newRow("never detected") << QStringLiteral("repeated-grasp") << 1 << 0 << qQNaN() << qQNaN();
    }
    void countsRatesAndDelays()
    {
        QFETCH(QString, mode);
        QFETCH(int, count);
        QFETCH(int, detected);
        QFETCH(double, delay);
        QFETCH(double, normalised);
        const std::vector<ModeMetrics> all = perModeMetrics(m_trajectories, m_modes, constantBand());
        const ModeMetrics *m = find(all, mode);
        QVERIFY(m);
        QCOMPARE(m->count, count);
        QCOMPARE(m->detected, detected);
        QCOMPARE(m->detectionRate, double(detected) / double(count));
        if (std::isnan(delay)) {
            QVERIFY(std::isnan(m->medianDelay));
            QVERIFY(std::isnan(m->medianDelayNormalised));
        } else {
            QVERIFY(qAbs(m->medianDelay - delay) < 1e-12);
            QVERIFY(qAbs(m->medianDelayNormalised - normalised) < 1e-12);
        }
    }

    void timestampAurocAgainstSuccesses()
    {
        const std::vector<ModeMetrics> all = perModeMetrics(m_trajectories, m_modes, constantBand());
        // Drop: positives 0.2, 0.9; negatives its own 0.1, 0.3 and the successes' 0.1, 0.25,
        // 0.4, 0.15, 0.6. 0.2 beats 0.1, 0.1, 0.15 (3 of 7), 0.9 beats all 7: 10/14.
        QVERIFY(qAbs(find(all, QStringLiteral("drop"))->timestampAuroc - 10.0 / 14.0) < 1e-12);
        // Swinging: every positive (0.8) above every negative (at most 0.7).
        QCOMPARE(find(all, QStringLiteral("swinging"))->timestampAuroc, 1.0);
    }

    void aurocUndefinedWithoutNegatives()
    {
        // Labelled failing from t = 0 and no successes: one class only.
        const std::vector<ModeMetrics> all =
            perModeMetrics({trajectory({0.9f, 0.9f}, 0)}, {QStringLiteral("drop")}, constantBand());
        QCOMPARE(int(all.size()), 1);
        QVERIFY(std::isnan(all[0].timestampAuroc));
        QCOMPARE(all[0].detectionRate, 1.0);
        QCOMPARE(all[0].medianDelay, 0.0);
    }

    void json()
    {
        const QJsonArray a = modeMetricsToJson(perModeMetrics(m_trajectories, m_modes, constantBand()));
        QCOMPARE(a.size(), 4);
        const QJsonObject stagnation = a.at(2).toObject();
        QCOMPARE(stagnation.value(QStringLiteral("mode")).toString(), QStringLiteral("stagnation"));
        QCOMPARE(stagnation.value(QStringLiteral("count")).toInt(), 3);
        QCOMPARE(stagnation.value(QStringLiteral("median_delay")).toDouble(), 5.0);
        QVERIFY(a.at(1).toObject().value(QStringLiteral("median_delay")).isNull());
    }
};

QTEST_GUILESS_MAIN(TestPerModeMetrics)
#include "tst_permodemetrics.moc"
