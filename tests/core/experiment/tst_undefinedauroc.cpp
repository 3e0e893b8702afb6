#include "statisticsrollouts.h"

#include "experiment/experimentrunner.h"
#include "experiment/experimenttables.h"
#include "eval/metrics.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

namespace {

EvaluatedTrajectory trajectory(int task, bool failed, float score)
{
    EvaluatedTrajectory t;
    t.key = QStringLiteral("t%1_%2_%3").arg(task).arg(failed).arg(score);
    t.task = task;
    t.failed = failed;
    t.scores = Eigen::VectorXf::Constant(3, score);
    t.labels = Eigen::VectorXf::Constant(3, failed ? 1.0f : 0.0f);
    return t;
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

} // namespace

// An evaluation split without a failure (or without a success) has no AUROC. Such a seed's
// value is null in its cell and in results.json, stays out of the mean and std, and the table
// says over how many seeds the mean was taken.
class TestUndefinedAuroc : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void splitWithoutFailureIsNullAndLeftOut()
    {
        const std::vector<EvaluatedTrajectory> good = {trajectory(0, false, 0.1f), trajectory(0, true, 0.9f),
                                                       trajectory(1, false, 0.2f), trajectory(1, true, 0.4f)};
        const std::vector<EvaluatedTrajectory> noFailure = {trajectory(0, false, 0.1f), trajectory(1, false, 0.7f)};
        const QJsonObject defined = metricsToJson(evaluateDetection(good, {}, {}));
        const QJsonObject undefined = metricsToJson(evaluateDetection(noFailure, {}, {}));
        QCOMPARE(defined.value(QStringLiteral("trajectory_auroc")).toDouble(), 1.0);
        QVERIFY(undefined.value(QStringLiteral("trajectory_auroc")).isNull());
        QVERIFY(undefined.value(QStringLiteral("timestamp_auroc")).isNull());

        // Three seeds, the second with a seen split that holds no failure.
        QJsonObject bySeed;
        for (int seed = 0; seed < 3; ++seed)
            bySeed.insert(QString::number(seed), QJsonObject{{QStringLiteral("applicable"), true},
                                                             {QStringLiteral("seen"), seed == 1 ? undefined : defined},
                                                             {QStringLiteral("unseen"), defined}});
        const QJsonObject cells{{QStringLiteral("data"), QJsonObject{{QStringLiteral("SAFE-MLP"), bySeed}}}};
        QJsonObject results = aggregateResults(cells, 3);
        const QJsonObject metrics = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("data")).toObject()
                                        .value(QStringLiteral("SAFE-MLP")).toObject().value(QStringLiteral("metrics")).toObject();
        const QJsonObject seen = metrics.value(QStringLiteral("seen.trajectory_auroc")).toObject();
        QCOMPARE(seen.value(QStringLiteral("mean")).toDouble(), 1.0); // not (1 + 1 + 0.5) / 3, nor with a 0
        QCOMPARE(seen.value(QStringLiteral("std")).toDouble(), 0.0);
        QCOMPARE(seen.value(QStringLiteral("count")).toInt(), 2);
        const QJsonArray values = seen.value(QStringLiteral("values")).toArray();
        QCOMPARE(values.size(), 3);
        QVERIFY(values[1].isNull());
        QCOMPARE(metrics.value(QStringLiteral("unseen.trajectory_auroc")).toObject().value(QStringLiteral("count")).toInt(), 3);

        results.insert(QStringLiteral("dataset_order"), QJsonArray{QStringLiteral("data")});
        const QString md = renderTables(results, QStringLiteral("overall"));
        QVERIFY2(md.contains(QStringLiteral("| SAFE-MLP | **100.0 ± 0.0 (2/3)** | **100.0 ± 0.0** |")), qPrintable(md));
    }

    void runnerStoresNullForTheSeed()
    {
        // Ten tasks, only task 1 fails. Seed 0 sees tasks {1, 3, 5}: its unseen split has no
        // failure; seed 1 sees {2, 5, 8}: its seen split has none (tst_experimentsplit).
        const QString path = statisticsrollouts::write(m_dir.filePath(QStringLiteral("stats.h5")), 10, 6,
                                                       [](int task, int r) { return task == 1 && r > 0; });
        const ExperimentPlan plan = statisticsrollouts::quickPlan({path}, m_dir.filePath(QStringLiteral("out")), 2);
        const QJsonObject results = runExperiments(plan).results;
        const QDir out(plan.outputDir);
        const QJsonObject seed0 = readJson(out.filePath(QStringLiteral("cells/stats/safe-mlp/seed0.json")));
        const QJsonObject seed1 = readJson(out.filePath(QStringLiteral("cells/stats/safe-mlp/seed1.json")));
        QVERIFY(seed0.value(QStringLiteral("seen")).toObject().value(QStringLiteral("trajectory_auroc")).isDouble());
        QVERIFY(seed0.value(QStringLiteral("unseen")).toObject().contains(QStringLiteral("trajectory_auroc")));
        QVERIFY(seed0.value(QStringLiteral("unseen")).toObject().value(QStringLiteral("trajectory_auroc")).isNull());
        QVERIFY(seed1.value(QStringLiteral("seen")).toObject().value(QStringLiteral("trajectory_auroc")).isNull());
        QVERIFY(seed1.value(QStringLiteral("unseen")).toObject().value(QStringLiteral("trajectory_auroc")).isDouble());

        // results.json holds the same: null for the seed, left out of the mean.
        const QJsonObject stored = readJson(out.filePath(QStringLiteral("results.json")));
        const QJsonObject seen = stored.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("stats")).toObject()
                                     .value(QStringLiteral("SAFE-MLP")).toObject().value(QStringLiteral("metrics")).toObject()
                                     .value(QStringLiteral("seen.trajectory_auroc")).toObject();
        QCOMPARE(seen.value(QStringLiteral("count")).toInt(), 1);
        QVERIFY(seen.value(QStringLiteral("values")).toArray()[1].isNull());
        QCOMPARE(seen.value(QStringLiteral("mean")).toDouble(), seed0.value(QStringLiteral("seen")).toObject().value(QStringLiteral("trajectory_auroc")).toDouble());
        QFile tables(out.filePath(QStringLiteral("tables.md")));
        QVERIFY(tables.open(QIODevice::ReadOnly));
        QVERIFY(tables.readAll().contains("(1/2)"));
    }
};

QTEST_GUILESS_MAIN(TestUndefinedAuroc)
#include "tst_undefinedauroc.moc"
