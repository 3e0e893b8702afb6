#include "active/activelearning.h"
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

private Q_SLOTS:
    void roundsAccumulateLabelsAndImprove()
    {
        std::mt19937 rng(2);
        std::normal_distribution<float> normal;
        const int n = 30, T = 25, F = 6;
        RowMatrixXf features(n * T, F);
        TrainingSet pool;
        pool.features = &features;
        pool.offsets = {0};
        pool.targets.resize(n * T);
        for (int i = 0; i < n; ++i) {
            const bool failed = i % 3 == 0;
            const Eigen::VectorXf y = timestepLabels(T, failed, failed ? 10 : -1, -1);
            for (int t = 0; t < T; ++t) {
                for (int f = 0; f < F; ++f)
                    features(i * T + t, f) = normal(rng) + (f == 0 ? 2.0f * y[t] : 0.0f);
                pool.targets[i * T + t] = y[t];
            }
            pool.offsets.push_back((i + 1) * T);
            pool.failed.push_back(failed);
            pool.labeled.push_back(0);
        }
        DetectorConfig config;
        config.hiddenLayers = {8};
        TrainingOptions options;
        options.epochs = 1;
        const Detector start = trainDetector(config, LabelSource::Weak, pool, nullptr, options).detector; // targets unused: labeled is all 0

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
