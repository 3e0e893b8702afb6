#include "simulatedrollouts.h"

#include "data/dataerror.h"
#include "experiment/experimentmanifest.h"
#include "experiment/experimentmerge.h"
#include "experiment/experimentrunner.h"
#include "experiment/learningcurverunner.h"
#include "experiment/paralleljobs.h"
#include "experiment/shardspec.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

using namespace failurespot;

// Parallel cells, shards and merging: a cell's shard depends only on its id and N, a run with
// two jobs, and three shards merged, give the single-process run's results.json exactly, and
// bad shard specs, folders of other configurations, missing and corrupt cells are named.
class TestExperimentShards : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_pi0, m_fast;

    QString simulate(const char *policy, int rollouts, const QString &name)
    {
        return simulatedrollouts::write(m_dir.filePath(name + QStringLiteral(".h5")), QLatin1String(policy), rollouts);
    }

    ExperimentPlan plan(const QString &out) const
    {
        ExperimentPlan p;
        p.datasets = {m_pi0, m_fast};
        p.methods = {QStringLiteral("MLP"), QStringLiteral("FailureSpot-MLP"), QStringLiteral("STAC"), QStringLiteral("SAFE-MLP")};
        p.seeds = 2;
        p.outputDir = m_dir.filePath(out);
        p.options.mlpEpochs = 3;
        p.options.safeMlpEpochs = 3;
        p.options.fineTuneEpochs = 3;
        p.options.hidden = 16;
        return p;
    }

    LearningCurvePlan curvePlan(const QString &out) const
    {
        LearningCurvePlan p;
        p.datasets = {m_pi0};
        p.strategies = {QStringLiteral("random"), QStringLiteral("entropy"), QStringLiteral("oracle")};
        p.seeds = 2;
        p.roundFraction = 0.1;
        p.maxFraction = 0.3;
        p.outputDir = m_dir.filePath(out);
        p.options.mlpEpochs = 3;
        p.options.fineTuneEpochs = 3;
        p.options.hidden = 16;
        return p;
    }

    static QJsonObject readJson(const QString &path)
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        return QJsonDocument::fromJson(f.readAll()).object();
    }

    // learning-curves.json keeps each curve's "seconds", the one field that records time.
    static QJsonValue withoutTimes(const QJsonValue &v)
    {
        if (v.isArray()) {
            QJsonArray a;
            for (const QJsonValue &x : v.toArray())
                a.append(withoutTimes(x));
            return a;
        }
        if (!v.isObject())
            return v;
        QJsonObject o;
        const QJsonObject in = v.toObject();
        for (auto it = in.begin(); it != in.end(); ++it)
            if (it.key() != QLatin1String("seconds"))
                o.insert(it.key(), withoutTimes(it.value()));
        return o;
    }

    static QString errorOf(const std::function<void()> &f)
    {
        try {
            f();
        } catch (const DataError &e) {
            return e.text();
        }
        return {};
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_pi0 = simulate("pi0", 10, QStringLiteral("pi0"));
        m_fast = simulate("pi0-fast", 10, QStringLiteral("pi0-fast"));
    }

    void shardSpecs()
    {
        QCOMPARE(parseShardSpec(QStringLiteral("2/4")).index, 2);
        QCOMPARE(parseShardSpec(QStringLiteral(" 4/4")).count, 4);
        QVERIFY(parseShardSpec(QStringLiteral("1/1")).isWhole());
        for (const char *bad : {"3/2", "0/0", "x/4", "0/4", "1/0", "2", "1/2/3", "-1/2", ""}) {
            const QString message = errorOf([&] { parseShardSpec(QLatin1String(bad)); });
            QVERIFY2(message.contains(QStringLiteral("--shard")) && message.contains(QStringLiteral("'%1'").arg(QLatin1String(bad))),
                     qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(bad), message)));
        }
        QVERIFY(errorOf([] { parseShardSpec(QStringLiteral("3/2")); }).contains(QStringLiteral("between 1 and the count 2")));
    }

    void cellHashIsStableAndShardsPartition()
    {
        // SHA-1's first 8 bytes, computed independently (Python's hashlib).
        QCOMPARE(stableCellHash(QStringLiteral("pi0/mlp/seed0")), Q_UINT64_C(0x449777e5a81cc3b4));
        QCOMPARE(stableCellHash(QStringLiteral("pi0/safe-mlp/seed2")), Q_UINT64_C(0xaa6d106a36af0a77));
        QStringList ids;
        for (const char *method : {"mlp", "safe-mlp", "stac", "failurespot-lstm", "logpzo"})
            for (int seed = 0; seed < 20; ++seed)
                ids << QStringLiteral("pi0/%1/seed%2").arg(QLatin1String(method)).arg(seed);
        for (int n = 1; n <= 6; ++n) {
            std::vector<int> sizes(size_t(n), 0);
            for (const QString &id : ids) {
                int owners = 0;
                for (int i = 1; i <= n; ++i)
                    if (ShardSpec{i, n}.owns(id)) {
                        ++owners;
                        ++sizes[size_t(i - 1)];
                    }
                QCOMPARE(owners, 1);
            }
            for (int size : sizes) // 100 ids: no shard is empty or holds most of them
                QVERIFY2(size > 100 / n / 3 && size < 100 * 2 / n + 5, qPrintable(QString::number(size)));
        }
    }

    void parallelRunsEveryTaskOnceAndRethrows()
    {
        std::mutex mutex;
        std::multiset<int> seen;
        std::set<std::thread::id> threads;
        runParallel(JobOptions{2, 1}, 50, [&](int i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            std::lock_guard lock(mutex);
            seen.insert(i);
            threads.insert(std::this_thread::get_id());
        });
        QCOMPARE(int(seen.size()), 50);
        QCOMPARE(int(std::set<int>(seen.begin(), seen.end()).size()), 50);
        QCOMPARE(int(threads.size()), 2);
        std::atomic<int> started{0};
        QVERIFY_THROWS_EXCEPTION(DataError, runParallel(JobOptions{2, 1}, 100, [&](int i) {
                                     ++started;
                                     if (i == 3)
                                         throw DataError(QStringLiteral("f"), QString(), QString(), QStringLiteral("boom"));
                                     // The others take a while, so stopping early is visible.
                                     std::this_thread::sleep_for(std::chrono::milliseconds(2));
                                 }));
        QVERIFY(started.load() < 100);
    }

    void jobsAndShardsGiveTheSingleProcessResults()
    {
        const QJsonObject single = runExperiments(plan(QStringLiteral("single"))).results;
        QVERIFY(!single.isEmpty());

        ExperimentPlan two = plan(QStringLiteral("two-jobs"));
        two.jobs = JobOptions{2, 1};
        QCOMPARE(runExperiments(two).results, single);

        // Three shards, two of them at the same time on one shared folder, the third apart.
        ExperimentRun first, second;
        std::thread a([&] {
            ExperimentPlan p = plan(QStringLiteral("shared"));
            p.shard = ShardSpec{1, 3};
            first = runExperiments(p);
        });
        std::thread b([&] {
            ExperimentPlan p = plan(QStringLiteral("shared"));
            p.shard = ShardSpec{2, 3};
            second = runExperiments(p);
        });
        a.join();
        b.join();
        ExperimentPlan third = plan(QStringLiteral("apart"));
        third.shard = ShardSpec{3, 3};
        const ExperimentRun last = runExperiments(third);
        QVERIFY(first.results.isEmpty() && second.results.isEmpty() && last.results.isEmpty());
        QCOMPARE(first.computed + second.computed + last.computed, 16); // 2 datasets x 4 methods x 2 seeds
        QVERIFY(first.computed > 0 && second.computed > 0 && last.computed > 0);
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("shared/results.json"))));

        // Only two shards: the third's cells are named missing and nothing is written.
        const MergeReport partial = mergeExperiments({m_dir.filePath(QStringLiteral("shared"))}, m_dir.filePath(QStringLiteral("partial")));
        QCOMPARE(partial.missing.size(), last.computed);
        QVERIFY(partial.results.isEmpty());
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("partial/results.json"))));

        const MergeReport merged = mergeExperiments({m_dir.filePath(QStringLiteral("shared")), m_dir.filePath(QStringLiteral("apart"))},
                                                    m_dir.filePath(QStringLiteral("merged")));
        QVERIFY2(merged.missing.isEmpty(), qPrintable(merged.missing.join(u',')));
        QCOMPARE(merged.cells, 16);
        QCOMPARE(merged.results, single);
        QCOMPARE(readJson(m_dir.filePath(QStringLiteral("merged/results.json"))), readJson(m_dir.filePath(QStringLiteral("single/results.json"))));
        QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("merged/tables.md"))));
        QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("merged/scores/pi0/mlp/seed1.csv"))));

        // A corrupt cell: named and skipped by merge (so missing), recomputed by the next run.
        const QString cell = m_dir.filePath(QStringLiteral("merged/cells/pi0/stac/seed0.json"));
        QFile corrupt(cell);
        QVERIFY(corrupt.open(QIODevice::WriteOnly | QIODevice::Truncate));
        corrupt.write("{\"applicable\": tru");
        corrupt.close();
        const MergeReport again = mergeExperiments({m_dir.filePath(QStringLiteral("merged"))}, m_dir.filePath(QStringLiteral("merged")));
        QCOMPARE(again.corrupt.size(), 1);
        QVERIFY(again.corrupt.first().contains(QStringLiteral("pi0/stac/seed0.json")));
        QCOMPARE(again.missing, QStringList{QStringLiteral("pi0/stac/seed0")});
        const ExperimentRun rerun = runExperiments(plan(QStringLiteral("merged")));
        QCOMPARE(rerun.computed, 1);
        QCOMPARE(rerun.corrupt.size(), 1);
        QCOMPARE(rerun.results, single);
    }

    void mismatchedConfigurationsAreRefused()
    {
        ExperimentPlan base = plan(QStringLiteral("config-a"));
        base.methods = {QStringLiteral("STAC")};
        runExperiments(base);
        ExperimentPlan seeds = base;
        seeds.seeds = 3;
        seeds.outputDir = m_dir.filePath(QStringLiteral("config-b"));
        runExperiments(seeds);
        QString message = errorOf([&] { mergeExperiments({base.outputDir, seeds.outputDir}, m_dir.filePath(QStringLiteral("config-m"))); });
        QVERIFY2(message.contains(QStringLiteral("seeds: 2 in")) && message.contains(QStringLiteral("3 in")), qPrintable(message));

        ExperimentPlan methods = base;
        methods.methods = {QStringLiteral("STAC"), QStringLiteral("MLP")};
        methods.outputDir = m_dir.filePath(QStringLiteral("config-c"));
        runExperiments(methods);
        message = errorOf([&] { mergeExperiments({base.outputDir, methods.outputDir}, m_dir.filePath(QStringLiteral("config-m"))); });
        QVERIFY2(message.contains(QStringLiteral("methods:")), qPrintable(message));

        // Another file under the same name: a different fingerprint, refused by merge and by a
        // rerun into the folder.
        QDir().mkpath(m_dir.filePath(QStringLiteral("other")));
        const QString other = simulate("pi0", 12, QStringLiteral("other/pi0"));
        ExperimentPlan data = base;
        data.datasets = {other, m_fast};
        data.outputDir = m_dir.filePath(QStringLiteral("config-d"));
        runExperiments(data);
        message = errorOf([&] { mergeExperiments({base.outputDir, data.outputDir}, m_dir.filePath(QStringLiteral("config-m"))); });
        QVERIFY2(message.contains(QStringLiteral("dataset pi0: fingerprint")), qPrintable(message));
        data.outputDir = base.outputDir;
        message = errorOf([&] { runExperiments(data); });
        QVERIFY2(message.contains(QStringLiteral("another configuration")) && message.contains(QStringLiteral("dataset pi0")), qPrintable(message));

        ExperimentPlan epochs = base;
        epochs.options.mlpEpochs = 4;
        message = errorOf([&] { runExperiments(epochs); });
        QVERIFY2(message.contains(QStringLiteral("options.mlp_epochs: 3 in the folder, 4 now")), qPrintable(message));
        QVERIFY(!errorOf([&] { mergeExperiments({m_dir.filePath(QStringLiteral("nowhere"))}, m_dir.filePath(QStringLiteral("x"))); }).isEmpty());
    }

    void learningCurvesShardAndMerge()
    {
        const QJsonObject single = runLearningCurves(curvePlan(QStringLiteral("curves-single"))).results;
        QVERIFY(!single.isEmpty());
        LearningCurvePlan parallel = curvePlan(QStringLiteral("curves-two-jobs"));
        parallel.jobs = JobOptions{2, 1};
        QCOMPARE(withoutTimes(runLearningCurves(parallel).results), withoutTimes(single));
        QStringList dirs;
        int computed = 0;
        for (int i = 1; i <= 2; ++i) {
            LearningCurvePlan p = curvePlan(QStringLiteral("curves-shard%1").arg(i));
            p.shard = ShardSpec{i, 2};
            const ExperimentRun run = runLearningCurves(p);
            QVERIFY(run.results.isEmpty() || run.otherShards == 0);
            computed += run.computed;
            dirs << p.outputDir;
        }
        QCOMPARE(computed, 6);
        const MergeReport merged = mergeExperiments(dirs, m_dir.filePath(QStringLiteral("curves-merged")));
        QVERIFY(merged.missing.isEmpty());
        QCOMPARE(merged.kind, QStringLiteral("learning-curve"));
        QCOMPARE(withoutTimes(merged.results), withoutTimes(single));
        QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("curves-merged/learning-curves.md"))));
    }
};

QTEST_GUILESS_MAIN(TestExperimentShards)
#include "tst_experimentshards.moc"
