#include "signals/actionsignals.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

// Hand-computed cases of the method's formulas, one per branch.
class TestActionSignals : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void chunkedPolicy()
    {
        // H = 3, K = 1, D = 2 -> M = min(1, 2) = 1: c_t = || a_{t-1}^2 - a_t^1 ||
        RowMatrixXf chunks(2, 6);
        chunks << 3, 4, 0, 0, 6, 8,  //
            0, 3, 1, 1, 0, 0;
        const ActionSignals s = computeActionSignals(chunks, 3, 1, 2);
        QCOMPARE(s.consistency[0], 0.0f);
        // a_0^2 = (0,0), a_1^1 = (0,3) -> 3
        QCOMPARE(s.consistency[1], 3.0f);
        QCOMPARE(s.magnitude[0], (5.0f + 0.0f + 10.0f) / 3.0f);
        QCOMPARE(s.execMagnitude[0], 5.0f);
        QCOMPARE(s.magnitude[1], (3.0f + std::sqrt(2.0f) + 0.0f) / 3.0f);
    }

    void overlapOfSeveralActions()
    {
        // H = 4, K = 2, D = 1 -> M = 2: c_t = ( |a_{t-1}^3 - a_t^1| + |a_{t-1}^4 - a_t^2| ) / 2
        RowMatrixXf chunks(2, 4);
        chunks << 1, 2, 3, 4,  //
            3.5, 2, 9, 9;
        const ActionSignals s = computeActionSignals(chunks, 4, 2, 1);
        QCOMPARE(s.consistency[1], (0.5f + 2.0f) / 2.0f);
        QCOMPARE(s.execMagnitude[1], (3.5f + 2.0f) / 2.0f);
        QCOMPARE(s.magnitude[1], (3.5f + 2.0f + 9.0f + 9.0f) / 4.0f);
    }

    void autoregressivePolicy()
    {
        // H = K = 1: c_t = || a_{t-1} - a_t ||, r = r_exec = || a_t ||
        RowMatrixXf chunks(3, 2);
        chunks << 0, 0, 3, 4, 3, 4;
        const ActionSignals s = computeActionSignals(chunks, 1, 1, 2);
        QCOMPARE(s.consistency[1], 5.0f);
        QCOMPARE(s.consistency[2], 0.0f);
        QCOMPARE(s.magnitude, s.execMagnitude);
        QCOMPARE(s.magnitude[1], 5.0f);
    }

    void ema()
    {
        Eigen::VectorXf u(3);
        u << 1, 2, 4;
        const Eigen::VectorXf e = exponentialMovingAverage(u, 0.8f);
        QCOMPARE(e[0], 1.0f);
        QVERIFY(std::abs(e[1] - (0.8f * 1 + 0.2f * 2)) < 1e-6f);
        QVERIFY(std::abs(e[2] - (0.8f * 1.2f + 0.2f * 4)) < 1e-6f);
    }

    void combined()
    {
        ActionSignals s;
        s.consistency = Eigen::VectorXf::Constant(2, 1.0f);
        s.magnitude = Eigen::VectorXf::Constant(2, 2.0f);
        s.execMagnitude = Eigen::VectorXf::Constant(2, 3.0f);
        // constant signals: E(u) = u, so s = 2c + 2 eta1 r + 2 eta2 r_exec
        const Eigen::VectorXf v = combineSignals(s, {0.5f, -1.0f, 0.8f});
        QCOMPARE(v[1], 2.0f + 2.0f - 6.0f);
    }
};

QTEST_GUILESS_MAIN(TestActionSignals)
#include "tst_actionsignals.moc"
