#include "active/activelearning.h"
#include "active/annotationcost.h"
#include "active/strategybandit.h"
#include "model/trainingdata.h"

#include <QTest>

#include <random>
#include <set>

using namespace failurespot;

// Rounds of selection with retraining: labels accumulate, nothing is proposed twice, and the
// timestep AUROC on the pool improves over the weakly pretrained start.
class TestActiveLearning : public QObject
{
    Q_OBJECT

    // 30 trajectories of 25 steps, every third failing at t = 10, feature 0 tracking the label.
    struct Pool
    {
        RowMatrixXf features;
        TrainingSet set;
        Detector start;
    };
    // Filled in place: the training set points at the pool's own feature matrix.
    static void makePool(Pool &pool, int n = 30, int T = 25)
    {
        std::mt19937 rng(2);
        std::normal_distribution<float> normal;
        const int F = 6;
        pool.features.resize(n * T, F);
        pool.set.features = &pool.features;
        pool.set.offsets = {0};
        pool.set.targets.resize(n * T);
        for (int i = 0; i < n; ++i) {
            const bool failed = i % 3 == 0;
            const Eigen::VectorXf y = timestepLabels(T, failed, failed ? 10 : -1, -1);
            for (int t = 0; t < T; ++t) {
                for (int f = 0; f < F; ++f)
                    pool.features(i * T + t, f) = normal(rng) + (f == 0 ? 2.0f * y[t] : 0.0f);
                pool.set.targets[i * T + t] = y[t];
            }
            pool.set.offsets.push_back((i + 1) * T);
            pool.set.failed.push_back(failed);
            pool.set.labeled.push_back(0);
        }
        DetectorConfig config;
        config.hiddenLayers = {8};
        TrainingOptions options;
        options.epochs = 1;
        pool.start = trainDetector(config, LabelSource::Weak, pool.set, nullptr, options).detector;
    }

private Q_SLOTS:
    void auditDrawsAreRandomCountedAndNeverTrained()
    {
        Pool pool;
        makePool(pool);
        ActiveLearningOptions al;
        al.schedule = {4, 8, 12};
        al.training.epochs = 5;
        al.auditShare = 0.25;
        al.auditOrder = {29, 28, 27, 26, 25, 24, 23, 22, 21, 20};
        const auto rounds = runActiveLearning(pool.start, pool.set, {}, al);
        QCOMPARE(rounds.size(), size_t(3));
        std::set<int> seen;
        size_t audits = 0;
        for (size_t r = 0; r < rounds.size(); ++r) {
            const int labels = al.schedule[r];
            QCOMPARE(int(rounds[r].auditSoFar.size()), auditCount(0.25, labels)); // 1, 2, 3
            audits += rounds[r].audit.size();
            QCOMPARE(rounds[r].auditSoFar.size(), audits);
            QCOMPARE(int(rounds[r].picked.size() + rounds[r].audit.size()), labels - (r ? al.schedule[r - 1] : 0));
            for (int i : rounds[r].audit)
                QVERIFY(seen.insert(i).second);
            for (const RankedTrajectory &p : rounds[r].picked)
                QVERIFY(seen.insert(p.index).second); // an audit draw is never also picked
        }
        QCOMPARE(rounds.back().auditSoFar, (std::vector<int>{29, 28, 27})); // in the audit order
        // The last model is what training on the picked trajectories alone gives: audit labels
        // never enter the loss.
        TrainingSet only = pool.set;
        for (const auto &r : rounds)
            for (const RankedTrajectory &p : r.picked)
                only.labeled[size_t(p.index)] = 1;
        TrainingOptions training = al.training;
        training.seed = al.training.seed + 3u;
        const Detector expected = trainDetector(pool.start.config, LabelSource::Timestamp, only, nullptr, training, {}, &pool.start).detector;
        const Eigen::VectorXf a = rounds.back().detector.score(pool.features.topRows(25));
        const Eigen::VectorXf b = expected.score(pool.features.topRows(25));
        QVERIFY2((a - b).cwiseAbs().maxCoeff() < 1e-6f, "the audit labels changed the model");
    }

    void autoDrawsArmsAndRewardsThem()
    {
        Pool pool;
        makePool(pool);
        ActiveLearningOptions al;
        al.strategy = SelectionStrategy::Auto;
        al.schedule = {4, 8, 12, 16};
        al.training.epochs = 5;
        al.auditShare = 0.25;
        const auto rounds = runActiveLearning(pool.start, pool.set, {}, al);
        const auto again = runActiveLearning(pool.start, pool.set, {}, al);
        const std::vector<SelectionStrategy> &arms = StrategyBandit::defaultArms();
        for (size_t r = 0; r < rounds.size(); ++r) {
            QVERIFY(std::find(arms.begin(), arms.end(), rounds[r].arm) != arms.end());
            QCOMPARE(rounds[r].arm, again[r].arm); // seeded: a rerun draws the same arms
            QVERIFY(rounds[r].reward >= 0.0 && rounds[r].reward <= 1.0);
            QCOMPARE(rounds[r].reward, StrategyBandit::rewardFor(rounds[r].auditBefore, rounds[r].auditAfter));
        }
    }

    void banditShiftsTowardTheRewardedArm()
    {
        StrategyBandit bandit(StrategyBandit::defaultArms(), 16);
        const std::vector<double> start = bandit.probabilities();
        for (double p : start)
            QVERIFY(std::abs(p - 0.25) < 1e-12); // uniform before any reward
        QCOMPARE(bandit.choose(0.0), 0);
        QCOMPARE(bandit.choose(0.999), 3);
        for (int r = 0; r < 10; ++r) {
            bandit.update(1, 1.0); // stratified always teaches
            bandit.update(0, 0.0); // entropy never does
        }
        const std::vector<double> p = bandit.probabilities();
        QVERIFY2(p[1] > 0.5, qPrintable(bandit.describe()));
        QVERIFY(p[0] >= bandit.gamma() / 4 - 1e-12); // exploration keeps every arm alive
        QCOMPARE(StrategyBandit::rewardFor(0.70, 0.72), 0.6);
        QCOMPARE(StrategyBandit::rewardFor(0.70, 0.50), 0.0);
        QCOMPARE(StrategyBandit::rewardFor(std::nan(""), 0.5), 0.5);
    }

    void costModelFitsTheRecordedTimes()
    {
        // 12 labels at exactly 8 s + 0.5 s per timestep: the fit finds both parts.
        std::vector<RecordedCost> records;
        for (int k = 0; k < 12; ++k)
            records.push_back({8.0 + 0.5 * (20 + 10 * k), 20 + 10 * k});
        const AnnotationCostModel fitted = fitCostModel(records);
        QVERIFY(std::abs(fitted.fixedSeconds - 8.0) < 1e-9);
        QVERIFY(std::abs(fitted.secondsPerTimestep - 0.5) < 1e-9);
        QCOMPARE(fitted.samples, 12);
        QCOMPARE(fitted.seconds(100), 58.0);
        // Too few, or one trajectory length only: the documented default.
        records.resize(kMinimumCostSamples - 1);
        QCOMPARE(fitCostModel(records).source, QStringLiteral("default"));
        QCOMPARE(fitCostModel(std::vector<RecordedCost>(12, RecordedCost{30.0, 50})).source, QStringLiteral("default"));
        // Longer trajectories that were quicker: no negative part per timestep.
        std::vector<RecordedCost> odd;
        for (int k = 0; k < 12; ++k)
            odd.push_back({100.0 - k, 10 + 10 * k});
        const AnnotationCostModel flat = fitCostModel(odd);
        QCOMPARE(flat.secondsPerTimestep, 0.0);
        QVERIFY(std::abs(flat.fixedSeconds - 94.5) < 1e-9);
    }

    void entropyPerSecondPrefersTheCheaperOfEqualUncertainty()
    {
        Eigen::VectorXf half = Eigen::VectorXf::Constant(10, 0.5f), sure = Eigen::VectorXf::Constant(10, 0.01f);
        // Scores: ln 2 / 90 = 0.0077, ln 2 / 30 = 0.0231, H(0.01) / 10 = 0.0056.
        std::vector<Candidate> c = {{0, half, {}, 90.0}, {1, half, {}, 30.0}, {2, sure, {}, 10.0}};
        const auto picked = selectTrajectories(c, 3, SelectionStrategy::EntropyPerSecond);
        QCOMPARE(picked[0].index, 1);
        QCOMPARE(picked[1].index, 0);
        QVERIFY(std::abs(picked[0].score - binaryEntropy(0.5) / 30.0) < 1e-9);
        QCOMPARE(picked[2].index, 2);
    }

    void roundsAccumulateLabelsAndImprove()
    {
        const int n = 30, T = 25;
        Pool made;
        makePool(made, n, T);
        const RowMatrixXf &features = made.features;
        const TrainingSet &pool = made.set;
        const Detector &start = made.start;
        std::vector<char> initial(size_t(n), 0);
        initial[0] = 1;
        ActiveLearningOptions al;
        al.schedule = {4, 8, 12};
        al.training.epochs = 30;
        al.training.learningRate = 1e-2f;
        int reports = 0;
        const auto rounds = runActiveLearning(start, pool, initial, al, [&](long long, long long, const QString &) {
            ++reports;
            return true;
        });
        QCOMPARE(rounds.size(), size_t(3));
        QVERIFY(reports >= 3);
        std::set<int> picked;
        for (const auto &r : rounds) {
            QCOMPARE(r.picked.size(), size_t(4));
            for (const auto &p : r.picked) {
                QVERIFY(p.index != 0);             // initially labeled
                QVERIFY(picked.insert(p.index).second); // never twice
            }
        }
        // Score the pool and compare separability before and after.
        auto separation = [&](const Detector &d) {
            double fail = 0, ok = 0;
            int nf = 0, no = 0;
            for (int i = 0; i < n; ++i) {
                const Eigen::VectorXf p = d.score(features.middleRows(i * T, T));
                for (int t = 12; t < T; ++t) {
                    if (pool.targets[i * T + t] > 0.5f) {
                        fail += p[t];
                        ++nf;
                    } else {
                        ok += p[t];
                        ++no;
                    }
                }
            }
            return fail / nf - ok / no;
        };
        QVERIFY2(separation(rounds.back().detector) > separation(start) + 0.2,
                 qPrintable(QStringLiteral("%1 -> %2").arg(separation(start)).arg(separation(rounds.back().detector))));
    }
};

QTEST_GUILESS_MAIN(TestActiveLearning)
#include "tst_activelearning.moc"
