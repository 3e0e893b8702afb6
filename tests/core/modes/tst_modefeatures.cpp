#include "modes/modefeatures.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <random>

using namespace failurespot;

namespace {

constexpr int kD = 4; // dx, dy, dz, gripper

// A hand-made trajectory: action(t, h) gives step h of the chunk predicted at t (kD values);
// the first `k` actions of each chunk are executed.
struct Made
{
    TrajectoryData data;
    ActionSignals signals;
};

Made make(int T, int H, int K, const std::function<Eigen::Vector4f(int, int)> &action)
{
    Made m;
    TrajectoryData &d = m.data;
    d.chunkSize = H;
    d.actionDim = kD;
    d.chunks.resize(T, H * kD);
    d.actions.resize(Eigen::Index(T) * K, kD);
    for (int t = 0; t < T; ++t) {
        d.envStep.push_back(t * K);
        for (int h = 0; h < H; ++h) {
            const Eigen::Vector4f a = action(t, h);
            // Element by element: a fixed-size block copy trips GCC 12's -Warray-bounds on AVX-512.
            for (int i = 0; i < kD; ++i) {
                d.chunks(t, h * kD + i) = a[i];
                if (h < K)
                    d.actions(t * K + h, i) = a[i];
            }
        }
    }
    m.signals = computeActionSignals(d.chunks, H, K, kD);
    return m;
}

ModeFeatures features(const Made &m, int onset = 0)
{
    return modeFeatures(m.data, m.signals, onset);
}

void verifyFinite(const ModeFeatures &f)
{
    QCOMPARE(int(f.values.size()), kModeFeatureCount);
    for (const double v : f.values)
        QVERIFY(std::isfinite(v));
}

} // namespace

class TestModeFeatures : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void names()
    {
        QCOMPARE(modeFeatureNames().size(), kModeFeatureCount);
        QCOMPARE(modeFeatureNames().at(int(ModeFeature::Repetition)), QStringLiteral("repetition"));
    }

    void repeatedMotionScoresHigh()
    {
        // The same three-chunk motion again and again (lag 3), against fresh random directions.
        const Eigen::Vector4f dirs[] = {{0.01f, 0, 0, 1}, {0, 0.01f, 0, 1}, {0, 0, -0.01f, 1}};
        const Made repeating = make(30, 4, 2, [&](int t, int) { return dirs[t % 3]; });
        std::mt19937 rng(5);
        std::normal_distribution<float> n(0.0f, 0.01f);
        std::vector<Eigen::Vector4f> random;
        for (int t = 0; t < 30; ++t)
            random.emplace_back(n(rng), n(rng), n(rng), 1.0f);
        const Made fresh = make(30, 4, 2, [&](int t, int) { return random[size_t(t)]; });
        const double high = features(repeating)[ModeFeature::Repetition];
        const double low = features(fresh)[ModeFeature::Repetition];
        QVERIFY2(high > 0.99, qPrintable(QString::number(high)));
        // The gripper is constant in both: it must not make the random motion look repeated.
        QVERIFY2(low < 0.5, qPrintable(QString::number(low)));
    }

    void frozenPolicyHasTinyPath()
    {
        const Made frozen = make(40, 5, 5, [](int, int) { return Eigen::Vector4f(1e-5f, 0, 0, 1); });
        const Made moving = make(40, 5, 5, [](int, int) { return Eigen::Vector4f(0.006f, 0.008f, 0, 1); });
        const ModeFeatures f = features(frozen), g = features(moving);
        QVERIFY(f[ModeFeature::PathLength] < 1e-4);
        QVERIFY(qAbs(g[ModeFeature::PathLength] - 0.01) < 1e-6); // |(0.006, 0.008)| per step
        QVERIFY(qAbs(g[ModeFeature::Straightness] - 1.0) < 1e-6);
        QCOMPARE(f[ModeFeature::GripperToggling], 0.0);
    }

    void oscillationGoesNowhere()
    {
        // Back and forth 3 cm every step: a long path and no net displacement.
        const Made swinging = make(40, 2, 1, [](int t, int) {
            return Eigen::Vector4f((t % 2 ? 0.03f : -0.03f), 0, 0, -1);
        });
        const ModeFeatures f = features(swinging);
        QVERIFY(qAbs(f[ModeFeature::PathLength] - 0.03) < 1e-6);
        QVERIFY(f[ModeFeature::NetDisplacement] < 1e-6);
        QVERIFY(f[ModeFeature::Straightness] < 0.05);
        // Each chunk disagrees with the previous one's overlap: c_t = 0.06 from t = 1 on.
        QVERIFY(f[ModeFeature::ConsistencyMean] > 0.05);
    }

    void gripperTogglesCounted_data()
    {
        QTest::addColumn<int>("period");  // env steps per gripper state
        QTest::addColumn<double>("rate"); // sign changes per executed step
        // 60 steps (T = 20, K = 3): changes at every multiple of the period below 60.
        QTest::newRow("every step") << 1 << 59.0 / 60.0;
        QTest::newRow("every 6 steps") << 6 << 9.0 / 60.0;
        QTest::newRow("never") << 1000 << 0.0;
    }
    void gripperTogglesCounted()
    {
        QFETCH(int, period);
        QFETCH(double, rate);
        const Made m = make(20, 3, 3, [&](int t, int h) {
            const int step = t * 3 + h;
            return Eigen::Vector4f(0.005f, 0, 0, (step / period) % 2 ? 1.0f : -1.0f);
        });
        QVERIFY2(qAbs(features(m)[ModeFeature::GripperToggling] - rate) < 1e-12,
                 qPrintable(QString::number(features(m)[ModeFeature::GripperToggling])));
    }

    void windowStartsAtTheOnset()
    {
        // Moving until t = 20, frozen after: from the onset on the path is tiny; an unknown
        // onset (-1) falls on the middle, which is also in the frozen half.
        const Made m = make(40, 2, 2, [](int t, int) {
            return t < 20 ? Eigen::Vector4f(0.01f, 0, 0, 1) : Eigen::Vector4f(0, 0, 0, 1);
        });
        QVERIFY(features(m, 0)[ModeFeature::PathLength] > 0.004);
        QCOMPARE(features(m, 20)[ModeFeature::PathLength], 0.0);
        QCOMPARE(features(m, -1)[ModeFeature::PathLength], 0.0);
        // An onset past the end is clamped to the last four timestamps.
        QCOMPARE(features(m, 500)[ModeFeature::PathLength], 0.0);
    }

    void degenerateInputsStayFinite()
    {
        verifyFinite(features(make(1, 1, 1, [](int, int) { return Eigen::Vector4f(0.01f, 0, 0, 1); }), 3));
        verifyFinite(features(make(2, 2, 1, [](int, int) { return Eigen::Vector4f::Zero(); })));
        // No actions at all (D = 0): everything but the signals is 0.
        TrajectoryData empty;
        empty.chunkSize = 1;
        empty.actionDim = 0;
        empty.chunks.resize(5, 0);
        const ActionSignals s = computeActionSignals(empty.chunks, 1, 1, 0);
        const ModeFeatures f = modeFeatures(empty, s, 2);
        verifyFinite(f);
        QCOMPARE(f[ModeFeature::GripperToggling], 0.0);
        QCOMPARE(f[ModeFeature::PathLength], 0.0);
        verifyFinite(modeFeatures(TrajectoryData(), ActionSignals(), 0));
    }

    void plainChunksWithoutActions()
    {
        // Files without executed actions: the first action of each chunk stands in.
        Made m = make(12, 3, 1, [](int t, int) { return Eigen::Vector4f(0.02f, 0, 0, t % 2 ? 1.0f : -1.0f); });
        m.data.actions.resize(0, kD);
        m.data.envStep.clear();
        const ModeFeatures f = features(m);
        QVERIFY(qAbs(f[ModeFeature::PathLength] - 0.02) < 1e-6);
        QVERIFY(qAbs(f[ModeFeature::GripperToggling] - 11.0 / 12.0) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestModeFeatures)
#include "tst_modefeatures.moc"
