#include "statisticsrollouts.h"

#include "data/dataerror.h"
#include "experiment/experimentrunner.h"

#include <QDir>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

// What the feature-based methods read: the policy's features, or the named per-step signals
// as columns. Only the feature matrix differs; the action-derived inputs stay the same.
class TestExperimentFeatures : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_path;

private Q_SLOTS:
    void initTestCase()
    {
        m_path = statisticsrollouts::write(m_dir.filePath(QStringLiteral("stats.h5")), 4, 5,
                                           [](int task, int r) { return (task + r) % 3 == 0; });
    }

    void signalsAreColumnsInSignalNameOrder()
    {
        const auto dataset = openRolloutDataset(m_path);
        QCOMPARE(dataset->info().signalNames.size(), int(std::size(statisticsrollouts::kSignals)));
        const DatasetArrays policy = loadDatasetArrays(*dataset);
        const DatasetArrays signals = loadDatasetArrays(*dataset, {}, true, FeatureSource::Signals);
        QCOMPARE(policy.features.rows.cols(), Eigen::Index(6));
        QCOMPARE(signals.features.rows.cols(), Eigen::Index(dataset->info().signalNames.size()));
        QCOMPARE(signals.features.offsets, policy.features.offsets);
        for (const TrajectoryInfo &t : dataset->trajectories()) {
            const TrajectoryData d = dataset->loadTrajectory(t.index);
            for (int c = 0; c < dataset->info().signalNames.size(); ++c)
                QCOMPARE(Eigen::VectorXf(signals.features.trajectory(t.index).col(c)), d.signals.at(dataset->info().signalNames[c]));
        }
        QCOMPARE(signals.actprobeInputs, policy.actprobeInputs);
        QCOMPARE(signals.failed, policy.failed);
        for (size_t i = 0; i < policy.signals.size(); ++i)
            QCOMPARE(signals.signals[i].consistency, policy.signals[i].consistency);
    }

    void noSignalsFailsClearly()
    {
        const QString path = statisticsrollouts::write(m_dir.filePath(QStringLiteral("none.h5")), 2, 2,
                                                       [](int, int) { return false; }, false);
        const auto dataset = openRolloutDataset(path);
        QVERIFY(dataset->info().signalNames.isEmpty());
        try {
            loadDatasetArrays(*dataset, {}, true, FeatureSource::Signals);
            QFAIL("features from signals of a file without signals");
        } catch (const DataError &e) {
            QVERIFY2(e.text().contains(QStringLiteral("field 'vla/signals'")), qPrintable(e.text()));
        }
    }

    void bothRunSideBySide()
    {
        ExperimentPlan plan = statisticsrollouts::quickPlan({m_path}, m_dir.filePath(QStringLiteral("out")), 1);
        plan.features = {FeatureSource::Policy, FeatureSource::Signals};
        const QJsonObject results = runExperiments(plan).results;
        QCOMPARE(results.value(QStringLiteral("dataset_order")).toArray(), (QJsonArray{QStringLiteral("stats"), QStringLiteral("stats (signals)")}));
        const QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
        for (const QString &name : {QStringLiteral("stats"), QStringLiteral("stats (signals)")}) {
            const QJsonObject safe = datasets.value(name).toObject().value(QStringLiteral("SAFE-MLP")).toObject();
            QVERIFY2(safe.value(QStringLiteral("applicable")).toBool(), qPrintable(name));
            QVERIFY(QFile::exists(QDir(plan.outputDir).filePath(QStringLiteral("cells/%1/safe-mlp/seed0.json").arg(name))));
        }
    }
};

QTEST_GUILESS_MAIN(TestExperimentFeatures)
#include "tst_experimentfeatures.moc"
