#include "simtestsupport.h"

#include "data/rolloutdataset.h"
#include "experiment/realism.h"
#include "experiment/realismcomparison.h"
#include "sim/rolloutsimulator.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace failurespot;
using namespace simtestsupport;

namespace {

SimulationOptions pi0(FeatureModel model, int rollouts, int featureDim)
{
    SimulationOptions o;
    o.policy = QStringLiteral("pi0");
    o.rolloutsPerTask = rollouts;
    o.featureDim = featureDim;
    o.featureModel = model;
    o.frameSize = 0;
    o.threads = 2;
    return o;
}

RealismReport realismOf(const QString &path, int seeds)
{
    const auto dataset = openRolloutDataset(path);
    RealismOptions options;
    options.seeds = seeds;
    return computeRealism(*dataset, options);
}

} // namespace

// The calibrated (V2) feature model: its mechanisms, that V1 still makes the files of earlier
// results, and that a V2 file's realism statistics match the real data's (docs/simulator.md).
class TestCalibratedSimulator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    // V1 must keep reproducing the files behind the results measured before calibration.
    // The sums were taken from the V1 code before V2 existed (same files, checked with
    // `failurespot-cli signals` and `realism --json` byte for byte).
    void v1MakesTheEarlierFiles()
    {
        SimulationOptions o = pi0(FeatureModel::V1, 4, 32);
        o.tasks = 3;
        o.seed = 11;
        double chunks = 0, features = 0;
        long long steps = 0;
        for (const SimulatedRollout &r : simulateAll(o)) {
            chunks += r.data.chunks.cast<double>().array().abs().sum();
            features += r.data.features.cast<double>().sum();
            steps += r.info.numSamples;
        }
        qInfo("V1 checksums: steps %lld, |chunks| %.6f, features %.6f", steps, chunks, features);
        QCOMPARE(steps, 3411ll);
        QVERIFY(std::abs(chunks - 35736.110399) < 1e-6 * chunks);
        QVERIFY(std::abs(features - 779.426622) < 1e-4 * std::abs(features) + 1e-3);
    }

    // V2 changes the features and the chunks' unexecuted actions only: the rollout itself
    // (executed actions, outcome, onsets, frames) is V1's, for every policy.
    void v2RolloutsAreV1Rollouts()
    {
        for (const QString &policy : PolicyProfile::names()) {
            SimulationOptions o1 = pi0(FeatureModel::V1, 4, 16);
            o1.policy = policy;
            o1.frameSize = 32;
            SimulationOptions o2 = o1;
            o2.featureModel = FeatureModel::V2;
            const auto a = simulateAll(o1), b = simulateAll(o2);
            QCOMPARE(a.size(), b.size());
            int tailsDiffer = 0;
            const int K = PolicyProfile::byName(policy)->execSteps, D = 7;
            for (size_t i = 0; i < a.size(); ++i) {
                QCOMPARE(a[i].data.actions, b[i].data.actions);
                QCOMPARE(a[i].info.success, b[i].info.success);
                QCOMPARE(a[i].info.gtTDev, b[i].info.gtTDev);
                QCOMPARE(a[i].info.gtTRec, b[i].info.gtTRec);
                QVERIFY(a[i].frames == b[i].frames);
                QCOMPARE(a[i].data.chunks.leftCols(K * D), b[i].data.chunks.leftCols(K * D));
                tailsDiffer += a[i].data.chunks != b[i].data.chunks ? 1 : 0;
                QVERIFY(a[i].data.features != b[i].data.features);
            }
            // Chunks longer than K carry the extra noise wherever the policy doubts.
            if (PolicyProfile::byName(policy)->chunkSize > K)
                QVERIFY(tailsDiffer > 0);
        }
    }

    // The V2 representation draws its own random numbers, so leaving features out (or changing
    // their width) never changes the rollout itself.
    void v2ActionsDoNotDependOnFeatures()
    {
        SimulationOptions with = pi0(FeatureModel::V2, 3, 64), without = with;
        with.tasks = without.tasks = 3;
        without.featureDim = 0;
        const auto a = simulateAll(with), b = simulateAll(without);
        QCOMPARE(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].data.chunks, b[i].data.chunks);
            QCOMPARE(a[i].data.actions, b[i].data.actions);
            QCOMPARE(a[i].info.gtTDev, b[i].info.gtTDev);
        }
        QCOMPARE(int(a[0].data.features.cols()), 64);
        QCOMPARE(b[0].data.features.size(), Eigen::Index(0));
    }

    // An unlucky start (one that will fail) samples noisier chunks before anything has gone
    // wrong. Under V1 failing rollouts are already a little noisier before t_dev (a repeated
    // grasp aims off before its first miss); V2 adds the unlucky start on top.
    void anUnluckyStartIsNoisierBeforeTheDeviation()
    {
        double ratios[2] = {0, 0};
        for (const FeatureModel model : {FeatureModel::V1, FeatureModel::V2}) {
            const auto all = simulateAll(pi0(model, 20, 0));
            double failing = 0, healthy = 0;
            int nFailing = 0, nHealthy = 0;
            for (const SimulatedRollout &r : all) {
                const int end = std::min(12, r.info.gtTDev >= 0 ? r.info.gtTDev : r.info.numTimestamps);
                if (end < 3)
                    continue;
                const double c = chunkOverlapDifference(r.data, 5, 1, end, true);
                if (!r.info.success)
                    failing += c, ++nFailing;
                else if (r.mode == FailureMode::None)
                    healthy += c, ++nHealthy;
            }
            QVERIFY(nFailing > 10 && nHealthy > 50);
            const double ratio = (failing / nFailing) / (healthy / nHealthy);
            qInfo("%s: chunk MSE before t_dev, failing / clean successes = %.2f", qPrintable(featureModelName(model)), ratio);
            ratios[model == FeatureModel::V1 ? 0 : 1] = ratio;
        }
        QVERIFY(ratios[1] > 1.15 * ratios[0]);
    }

    // The default-size V2 file (500 rollouts, no frames) against the real data, statistic by
    // statistic, the real statistics computed here from ../shared/data. Tolerances are the
    // calibration's (docs/simulator.md) for 2, 3 and 4, which one file measures steadily (spread
    // across simulation seeds under 0.01, 1 component and 0.01); widened where one file is
    // noisier: STAC's AUROC to 12 points (60 to 74 across simulation seeds 0-3). The V1 model
    // must be off where calibration changed it.
    void v2MatchesTheRealFeatureAndActionStatistics()
    {
        if (!haveRealData())
            QSKIP("../shared/data/pi05-robocasa or pi0-libero10 is absent: calibration not checked");
        QTemporaryDir dir;
        const QString v2 = dir.filePath(QStringLiteral("v2.h5")), v1 = dir.filePath(QStringLiteral("v1.h5"));
        RolloutSimulator(pi0(FeatureModel::V2, 50, 256)).write(v2);
        RolloutSimulator(pi0(FeatureModel::V1, 50, 256)).write(v1);
        // No SAFE-MLP seeds: statistics 1 and 5 are the next test's.
        const RealismReport sim = realismOf(v2, 0), old = realismOf(v1, 0);
        const RealismReport real = realismOf(robocasa(), 0), actions = realismOf(libero(), 0);

        // 2 and 4 by the report's own comparison (the intervals `realism --against` uses).
        const auto verdict = [](const RealismReport &file, const RealismReport &against, const QString &key) {
            for (const auto &[k, v] : compareRealism(file, against).verdicts)
                if (k == key)
                    return v;
            return RealismVerdict::NotAvailable;
        };
        qInfo("task share %.3f (real %.3f, V1 %.3f)", sim.taskShare, real.taskShare, old.taskShare);
        qInfo("effective dimension %d (real %d, V1 %d)", sim.effectiveDimension, real.effectiveDimension,
              old.effectiveDimension);
        qInfo("lag-1 %.3f (real %.3f)", sim.smoothness.median, real.smoothness.median);
        for (const QString &key : {QStringLiteral("task_share"), QStringLiteral("smoothness")})
            QVERIFY2(verdict(sim, real, key) == RealismVerdict::Consistent, qPrintable(key));
        QVERIFY(verdict(old, real, QStringLiteral("task_share")) == RealismVerdict::Inconsistent);
        // The effective dimension by the calibration's own tolerance, a factor of 2
        // (docs/simulator.md): the report's bootstrap over tasks gives each file a narrow
        // interval, and V2's 41 components lie outside RoboCasa's, so the report calls it
        // inconsistent (docs/results.md, "Realism with intervals"); the calibration claims less.
        const auto factor = [](int a, int b) { return double(std::max(a, b)) / double(std::max(1, std::min(a, b))); };
        QVERIFY2(factor(sim.effectiveDimension, real.effectiveDimension) <= 2.0, "V2's effective dimension");
        QVERIFY2(factor(old.effectiveDimension, real.effectiveDimension) > 2.0, "V1's effective dimension");

        QVERIFY(sim.action.applicable && actions.action.applicable);
        qInfo("STAC AUROC %.3f (real pi0 %.3f)", sim.action.stacAuroc, actions.action.stacAuroc);
        QVERIFY(std::abs(sim.action.stacAuroc - actions.action.stacAuroc) <= 0.12);
    }

    // Statistics 1 (at q = 1) and 5 need SAFE-MLP trained per seed, on the real hidden states
    // here and on the simulated file in the next function (two functions, so neither runs into
    // Qt Test's five-minute limit on a loaded machine).
    void realPredictabilityMeasured()
    {
        if (!haveRealData())
            QSKIP("../shared/data/pi05-robocasa is absent: calibration not checked");
        m_real = realismOf(robocasa(), 3);
        QVERIFY(m_real.early.applicable);
    }

    // Within 15 points of the real three-seed means (widened from 7: one file's five-seed means
    // spread about +-7 across simulation seeds 0-3, three-seed means more). Three seeds, not the
    // report's five, to keep the suite's time.
    void v2MatchesTheRealPredictability()
    {
        if (!m_real.early.applicable)
            QSKIP("the real statistics were not measured");
        QTemporaryDir dir;
        const QString v2 = dir.filePath(QStringLiteral("v2.h5"));
        RolloutSimulator(pi0(FeatureModel::V2, 50, 256)).write(v2);
        const RealismReport sim = realismOf(v2, 3);
        QVERIFY(sim.early.applicable);
        const double seen = sim.early.seen.back().mean(), unseen = sim.early.unseen.back().mean();
        qInfo("SAFE-MLP seen %.3f unseen %.3f gap %.3f (real %.3f %.3f %.3f)", seen, unseen, sim.early.gap.mean(),
              m_real.early.seen.back().mean(), m_real.early.unseen.back().mean(), m_real.early.gap.mean());
        QVERIFY(std::abs(seen - m_real.early.seen.back().mean()) <= 0.15);
        QVERIFY(std::abs(unseen - m_real.early.unseen.back().mean()) <= 0.15);
        QVERIFY(std::abs(sim.early.gap.mean() - m_real.early.gap.mean()) <= 0.15);
    }

private:
    static QString robocasa() { return QStringLiteral(FS_SHARED_DATA_DIR "/pi05-robocasa"); }
    static QString libero() { return QStringLiteral(FS_SHARED_DATA_DIR "/pi0-libero10"); }
    static bool haveRealData() { return QFileInfo(robocasa()).isDir() && QFileInfo(libero()).isDir(); }

    RealismReport m_real; // realPredictabilityMeasured's, for the function after it
};

QTEST_GUILESS_MAIN(TestCalibratedSimulator)
#include "tst_calibratedsimulator.moc"
