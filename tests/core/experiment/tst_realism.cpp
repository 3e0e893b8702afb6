#include "memorydataset.h"

#include "data/dataerror.h"
#include "eval/metrics.h"
#include "experiment/experimentsplit.h"
#include "experiment/realism.h"
#include "experiment/realismentries.h"
#include "experiment/realismunits.h"

#include <QTest>

#include <cmath>
#include <numeric>
#include <random>

using namespace failurespot;

// The detection side of the realism report (1 early predictability, 5 the seen/unseen gap,
// 6 the action side), its input checks, the bootstrap behind the intervals (units, resamples)
// and the whole report on in-memory files.
class TestRealism : public QObject
{
    Q_OBJECT

private:
    // Scores and outcomes of handmade trajectories, with the task minima computed from them.
    static DatasetArrays handmade(const std::vector<std::pair<bool, std::vector<float>>> &trajectories)
    {
        DatasetArrays d;
        std::vector<std::pair<int, int>> lengths;
        d.features.offsets.push_back(0);
        for (const auto &[failed, c] : trajectories) {
            d.failed.push_back(failed);
            d.task.push_back(0);
            ActionSignals s;
            s.consistency = Eigen::Map<const Eigen::VectorXf>(c.data(), Eigen::Index(c.size()));
            d.signals.push_back(s);
            d.features.offsets.push_back(d.features.offsets.back() + int(c.size()));
            lengths.emplace_back(0, int(c.size()));
        }
        d.taskMinSteps = taskMinimumSteps(lengths);
        return d;
    }

    // Ten tasks of 12 trajectories (4 failures); features [class offset + noise, t / 10, task].
    // Failures are twice as long, as in LIBERO. `separation` 0: the outcome is invisible.
    static void fill(MemoryDataset &dataset, float separation, int tasks = 10, bool withSignals = true)
    {
        std::mt19937 rng(11);
        std::normal_distribution<float> noise;
        for (int task = 0; task < tasks; ++task) {
            for (int k = 0; k < 12; ++k) {
                const bool failed = k % 3 == 0;
                const int T = failed ? 16 : 8;
                RowMatrixXf x(T, 3);
                Eigen::VectorXf mse(T);
                for (int t = 0; t < T; ++t) {
                    x.row(t) << (failed ? separation : 0.0f) + 0.1f * noise(rng), float(t) / 10.0f, float(task);
                    mse[t] = failed ? 2.0f : 1.0f;
                }
                dataset.add(task, failed, x, withSignals ? mse : Eigen::VectorXf());
            }
        }
    }

    // Tasks that differ in size, outcome mix, offset and length, so no statistic of a resample
    // equals the file's by accident: task k has 3 + k trajectories, features [k + noise, a
    // random walk, noise], chunk_mse higher on failures late in the rollout.
    static void fillUneven(MemoryDataset &dataset, int tasks)
    {
        std::mt19937 rng(29);
        std::normal_distribution<float> noise;
        for (int task = 0; task < tasks; ++task) {
            for (int k = 0; k < (tasks == 1 ? 12 : 3 + task); ++k) {
                const bool failed = (k + task) % 3 == 0;
                const int T = 6 + (k * 5 + task * 3) % 11;
                RowMatrixXf x(T, 3);
                Eigen::VectorXf mse(T);
                float walk = 0.0f;
                for (int t = 0; t < T; ++t) {
                    walk += noise(rng);
                    x.row(t) << float(task) + 0.3f * noise(rng), walk, noise(rng);
                    mse[t] = 1.0f + (failed ? float(t) / float(T) : 0.1f) + 0.2f * std::abs(noise(rng));
                }
                dataset.add(task, failed, x, mse);
            }
        }
    }

    // SAFE-MLP as the experiments train it (30 epochs, 256 hidden: under a second here; fewer
    // epochs leave the cumulative loss far from converged on 72 training trajectories).
    static RealismOptions seeds(int n = 2)
    {
        RealismOptions o;
        o.seeds = n;
        return o;
    }

private Q_SLOTS:
    void earlyWindowIsRelativeToTheShortestRollout()
    {
        QCOMPARE(earlyWindow(0.1, 30), 3);
        QCOMPARE(earlyWindow(0.1, 31), 4);
        QCOMPARE(earlyWindow(0.25, 10), 3);
        QCOMPARE(earlyWindow(0.5, 7), 4);
        QCOMPARE(earlyWindow(1.0, 7), 7);
        QCOMPARE(earlyWindow(0.1, 5), 1);  // never empty
        QCOMPARE(earlyWindow(0.1, 1), 1);
    }

    void earlyAurocSeesOnlyTheWindow()
    {
        // Shortest rollout 4. The failure's score rises at t = 2, so a window of 1 (q = 0.25)
        // sees a tie, one of 2 (q = 0.5) still does, 4 (q = 1) separates; the success's late
        // spike at t = 5 lies beyond every window and must not count.
        const DatasetArrays d = handmade({{false, {0.2f, 0.2f, 0.2f, 0.2f, 0.2f, 0.9f}}, {true, {0.2f, 0.2f, 0.5f, 0.5f, 0.5f, 0.5f}},
                                           {false, {0.2f, 0.2f, 0.2f, 0.2f}}});
        std::map<int, Eigen::VectorXf> scores;
        for (int i = 0; i < 3; ++i)
            scores[i] = d.signals[size_t(i)].consistency;
        const std::vector<int> all = {0, 1, 2};
        QCOMPARE(earlyTrajectoryAuroc(scores, all, d, 0.25), 0.5);
        QCOMPARE(earlyTrajectoryAuroc(scores, all, d, 0.5), 0.5);
        QCOMPARE(earlyTrajectoryAuroc(scores, all, d, 1.0), 1.0);
        QVERIFY(std::isnan(earlyTrajectoryAuroc(scores, {0, 2}, d, 1.0))); // no failure: undefined

        // q = 1 is exactly the protocol's trajectory AUROC (metrics.h).
        std::vector<EvaluatedTrajectory> evaluated;
        for (int i : all)
            evaluated.push_back({QString::number(i), 0, bool(d.failed[size_t(i)]), -1, scores[i], Eigen::VectorXf::Zero(scores[i].size())});
        evaluated[1].labels.setOnes();
        QCOMPARE(earlyTrajectoryAuroc(scores, all, d, 1.0), evaluateDetection(evaluated, d.taskMinSteps, {}).trajectoryAuroc);
    }

    void seededMeanSkipsUndefinedSeeds()
    {
        const SeededValue v{{0.5, std::nan(""), 0.7}};
        QCOMPARE(v.defined(), 2);
        QVERIFY(std::abs(v.mean() - 0.6) < 1e-12);
        QVERIFY(std::isnan(SeededValue{{std::nan("")}}.mean()));
    }

    void failureOnlySignalGivesStac100()
    {
        MemoryDataset dataset;
        DatasetArrays d = handmade({{false, {0, 0, 0, 0}}, {true, {0, 0, 1, 1, 1, 1, 1, 1}}, {false, {0, 0, 0}}, {true, {1, 1, 1, 1, 1}}});
        d.dataset = &dataset;
        d.hasOverlappingChunks = true;
        const ActionSide a = actionSide(d);
        QVERIFY(a.applicable);
        QCOMPARE(a.stacAuroc, 1.0);
        // The successes' mean consistency is 0: every ratio is undefined, and so is their mean.
        QVERIFY(std::isnan(a.ratio[0]) && std::isnan(a.meanRatio));
    }

    void consistencyRatioPerDecile()
    {
        // Success c_t = 1; failure c_t = 1 in the first half of its time, 3 in the second.
        MemoryDataset dataset;
        DatasetArrays d = handmade({{false, std::vector<float>(10, 1.0f)}, {true, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3}}});
        d.dataset = &dataset;
        d.hasOverlappingChunks = true;
        const ActionSide a = actionSide(d);
        for (size_t b = 0; b < 10; ++b)
            QCOMPARE(a.ratio[b], b < 5 ? 1.0 : 3.0);
        QCOMPARE(a.meanRatio, 2.0);
    }

    void actionSideNeedsOverlappingChunks()
    {
        MemoryDataset dataset;
        DatasetArrays d = handmade({{false, {0, 0}}, {true, {1, 1}}});
        d.dataset = &dataset;
        d.hasOverlappingChunks = false; // H = K and no chunk_mse signal
        QVERIFY(!actionSide(d).applicable);
        d.hasOverlappingChunks = true;
        d.hasActionSignals = false;
        QVERIFY(!actionSide(d).applicable);
    }

    void missingOutcomeIsAnError()
    {
        MemoryDataset dataset(QStringLiteral("no-outcome.h5"));
        fill(dataset, 1.0f, 4);
        dataset.info(5).hasSuccess = false;
        try {
            computeRealism(dataset, seeds());
            QFAIL("a trajectory without outcome was accepted");
        } catch (const DataError &e) {
            QCOMPARE(e.file(), QStringLiteral("no-outcome.h5"));
            QCOMPARE(e.trajectory(), QStringLiteral("demo_5"));
            QCOMPARE(e.field(), QStringLiteral("success"));
        }
    }

    void missingFeaturesIsAnError()
    {
        MemoryDataset dataset(QStringLiteral("no-features.h5"));
        fill(dataset, 1.0f, 4);
        dataset.info(2).hasFeatures = false;
        try {
            checkRealismInput(dataset);
            QFAIL("a trajectory without features was accepted");
        } catch (const DataError &e) {
            QCOMPARE(e.trajectory(), QStringLiteral("demo_2"));
            QCOMPARE(e.field(), QStringLiteral("vla/features"));
        }
    }

    void wholeReportOnSeparableData()
    {
        MemoryDataset dataset;
        fill(dataset, 2.0f);
        const RealismReport r = computeRealism(dataset, seeds());
        QCOMPARE(r.trajectories, 120);
        QCOMPARE(r.failures, 40);
        QCOMPARE(r.tasks, 10);
        QVERIFY(r.early.applicable);
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            for (const SeededValue *v : {&r.early.seen[k], &r.early.unseen[k]}) {
                QCOMPARE(int(v->perSeed.size()), 2);
                QCOMPARE(v->defined(), 2);
                // The outcome shows from the first step: even q = 0.1 separates.
                QVERIFY2(v->mean() > 0.95, qPrintable(QString::number(v->mean())));
            }
        }
        for (size_t s = 0; s < 2; ++s)
            QCOMPARE(r.early.gap.perSeed[s], r.early.seen[3].perSeed[s] - r.early.unseen[3].perSeed[s]);
        // Every task has the same outcomes and lengths, so only the task column differs between
        // tasks: its variance 8.25 of about 9.42.
        QVERIFY2(std::abs(r.taskShare - 0.876) < 0.01, qPrintable(QString::number(r.taskShare)));
        // Eigenvalues about 8.25 (task), 1.04 and 0.13 (separation and t, correlated): the task
        // alone is 88 % of the variance, two components 99 %.
        QCOMPARE(r.effectiveDimension, 2);
        QVERIFY(r.action.applicable);
        QCOMPARE(r.action.stacAuroc, 1.0);
        QCOMPARE(r.action.meanRatio, 2.0);
        QCOMPARE(r.resamples.unit, QStringLiteral("tasks"));
        QCOMPARE(r.resamples.units, 10);
        QCOMPARE(int(r.resamples.values.size()), kRealismResamples);
    }

    void invisibleOutcomeIsNotPredictable()
    {
        // Features do not depend on the outcome: SAFE-MLP cannot beat chance by much, which is
        // what the report must show (and what a leak of the failures' length would hide).
        MemoryDataset dataset;
        fill(dataset, 0.0f);
        const RealismReport r = computeRealism(dataset, seeds(1));
        QVERIFY2(std::abs(r.early.unseen[3].mean() - 0.5) < 0.2, qPrintable(QString::number(r.early.unseen[3].mean())));
    }

    void oneTaskSplitsItsRollouts()
    {
        // One task: SAFE-MLP trains on 60 % of its rollouts and is evaluated on the other 40 %
        // (the seen rows); there is no unseen set, so unseen and the gap are n/a (one task).
        MemoryDataset dataset;
        fill(dataset, 2.0f, 1, false);
        const RealismReport r = computeRealism(dataset, seeds());
        QVERIFY(r.early.applicable);
        QVERIFY(r.early.singleTask);
        QCOMPARE(r.early.seen[3].defined(), 2); // 2 of the 5 held-out rollouts failed: defined on both seeds
        QVERIFY(r.early.unseen[3].perSeed.empty() && r.early.gap.perSeed.empty());
        for (const RealismEntry &e : realismEntries(r))
            if (e.key.startsWith(QLatin1String("early.unseen")) || e.key == QLatin1String("gap"))
                QCOMPARE(e.reason, QString::fromLatin1(kNotApplicableUnseen));
        QVERIFY(!r.action.applicable); // no chunks, no chunk_mse
        // One task has no variance between tasks; what varies is the separation and t / 10.
        QCOMPARE(r.taskShare, 0.0);
        QCOMPARE(r.effectiveDimension, 2);
        QCOMPARE(r.smoothness.trajectories, 12);
        // The bootstrap draws trajectories.
        QCOMPARE(r.resamples.unit, QStringLiteral("trajectories"));
        QCOMPARE(r.resamples.units, 12);
        QCOMPARE(int(r.resamples.values.size()), kRealismResamples);
    }

    void unitsGiveTheFileStatistics_data()
    {
        QTest::addColumn<int>("tasks");
        QTest::addColumn<long long>("maxScatterDoubles");
        QTest::addColumn<int>("units");
        QTest::addColumn<bool>("grouped");
        QTest::newRow("ten tasks") << 10 << kMaxScatterDoubles << 10 << false;
        QTest::newRow("one task: trajectories") << 1 << kMaxScatterDoubles << 12 << false;
        // Room for 4 scatter matrices of 3 x 3: ten tasks pooled into 4 groups.
        QTest::newRow("tasks pooled into groups") << 10 << 36LL << 4 << true;
        QTest::newRow("trajectories pooled into groups") << 1 << 27LL << 3 << true;
    }

    void unitsGiveTheFileStatistics()
    {
        // Every unit drawn once is the file itself: the unit formulas must give its statistics.
        QFETCH(int, tasks);
        QFETCH(long long, maxScatterDoubles);
        QFETCH(int, units);
        QFETCH(bool, grouped);
        MemoryDataset dataset;
        fillUneven(dataset, tasks);
        const DatasetArrays data = loadDatasetArrays(dataset, {}, false);
        const RealismUnits u(data, 0, maxScatterDoubles);
        QCOMPARE(u.count(), units);
        QCOMPARE(u.grouped(), grouped);
        const RealismResample all = u.statistics(std::vector<int>(size_t(units), 1));
        QVERIFY2(std::abs(all.taskShare - taskVarianceShare(data.features, data.task)) < 1e-9, qPrintable(QString::number(all.taskShare)));
        QCOMPARE(all.effectiveDimension, double(effectiveDimension(data.features.rows)));
        QCOMPARE(all.smoothness, temporalSmoothness(data.features).median);
        const ActionSide a = actionSide(data);
        QVERIFY(std::abs(all.stacAuroc - a.stacAuroc) < 1e-12);
        QVERIFY(std::abs(all.meanRatio - a.meanRatio) < 1e-12);
    }

    void aResampleIsTheFileItDraws()
    {
        // Task 0 drawn twice, task 1 once, the rest never: the statistics of the file that holds
        // exactly those trajectories (task 0's twice).
        MemoryDataset dataset, drawn;
        fillUneven(dataset, 4);
        for (int copy : {0, 1, 2})
            for (int i = 0; i < dataset.size(); ++i) {
                const int task = dataset.trajectories()[size_t(i)].taskId;
                if ((copy < 2 && task == 0) || (copy == 2 && task == 1)) {
                    const TrajectoryData d = dataset.loadTrajectory(i);
                    drawn.add(task, !dataset.trajectories()[size_t(i)].success, d.features, d.signals.at(QStringLiteral("chunk_mse")));
                }
            }
        const DatasetArrays data = loadDatasetArrays(dataset, {}, false), expected = loadDatasetArrays(drawn, {}, false);
        const RealismResample r = RealismUnits(data).statistics({2, 1, 0, 0});
        QVERIFY(std::abs(r.taskShare - taskVarianceShare(expected.features, expected.task)) < 1e-9);
        QCOMPARE(r.effectiveDimension, double(effectiveDimension(expected.features.rows)));
        QCOMPARE(r.smoothness, temporalSmoothness(expected.features).median);
        QVERIFY(std::abs(r.stacAuroc - actionSide(expected).stacAuroc) < 1e-12);
        QVERIFY(std::abs(r.meanRatio - actionSide(expected).meanRatio) < 1e-12);
        // One task drawn alone has no variance between tasks.
        QCOMPARE(RealismUnits(data).statistics({0, 0, 4, 0}).taskShare, 0.0);
    }

    void resamplingIsSeeded()
    {
        MemoryDataset dataset;
        fillUneven(dataset, 5);
        const DatasetArrays data = loadDatasetArrays(dataset, {}, false);
        const RealismResamples a = resampleRealism(data, 30, 4), b = resampleRealism(data, 30, 4), c = resampleRealism(data, 30, 5);
        QCOMPARE(a.units, 5);
        QCOMPARE(a.unit, QStringLiteral("tasks"));
        bool differs = false;
        for (size_t k = 0; k < a.values.size(); ++k) {
            QCOMPARE(a.values[k].taskShare, b.values[k].taskShare);
            QCOMPARE(a.values[k].stacAuroc, b.values[k].stacAuroc);
            differs = differs || a.values[k].taskShare != c.values[k].taskShare;
        }
        QVERIFY(differs);
        std::mt19937 rng(1);
        const std::vector<int> w = resampleWeights(7, rng);
        QCOMPARE(int(w.size()), 7);
        QCOMPARE(std::accumulate(w.begin(), w.end(), 0), 7); // 7 draws with replacement
    }

    void cancelStops()
    {
        MemoryDataset dataset;
        fill(dataset, 2.0f);
        // Asked to stop after the first seed's training: no report, Cancelled.
        int trained = -1;
        QVERIFY_THROWS_EXCEPTION(Cancelled, computeRealism(dataset, seeds(), [&](long long done, long long, const QString &label) {
            if (label.contains(QLatin1String("SAFE-MLP")))
                trained = int(done);
            return trained < 1;
        }));
        QCOMPARE(trained, 1);
    }
};

QTEST_GUILESS_MAIN(TestRealism)
#include "tst_realism.moc"
