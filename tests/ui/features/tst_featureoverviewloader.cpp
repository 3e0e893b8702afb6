#include "featureoverviewloader.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

namespace {

QString simulateFrameless(const QTemporaryDir &dir, const QString &name, int rollouts, std::uint64_t seed)
{
    SimulationOptions o;
    o.tasks = 1;
    o.rolloutsPerTask = rollouts;
    o.featureDim = 24;
    o.frameSize = 0;
    o.seed = seed;
    o.threads = 0;
    const QString path = dir.filePath(name);
    RolloutSimulator(o).write(path);
    return path;
}

} // namespace

// The features view's fit runs off the GUI thread, once per dataset.
class TestFeatureOverviewLoader : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::shared_ptr<const RolloutDataset> m_first;
    std::shared_ptr<const RolloutDataset> m_second;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_first = openRolloutDataset(simulateFrameless(m_dir, QStringLiteral("a.h5"), 8, 1));
        m_second = openRolloutDataset(simulateFrameless(m_dir, QStringLiteral("b.h5"), 6, 2));
    }

    void fitsInTheBackgroundAndCachesByDataset()
    {
        FeatureOverviewLoader loader;
        QSignalSpy ready(&loader, &FeatureOverviewLoader::ready);
        loader.setDataset(m_first, QStringLiteral("first"));
        // Not done on the GUI thread: setDataset returns before the overview exists, which
        // comes through the event loop.
        QVERIFY(!loader.overview());
        QCOMPARE(ready.count(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, 30000);
        const auto overview = loader.overview();
        QVERIFY(overview);
        QCOMPARE(overview->components.count(), 8);
        QCOMPARE(overview->components.dimension(), 24);
        QCOMPARE(int(overview->tracks.size()), m_first->size());

        loader.setDataset(m_second, QStringLiteral("second"));
        QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 2, 30000);
        QCOMPARE(int(loader.overview()->tracks.size()), m_second->size());
        QCOMPARE(loader.fitCount(), 2);
        // Back to the first: the same overview at once, not a second fit.
        loader.setDataset(m_first, QStringLiteral("first"));
        QCOMPARE(ready.count(), 3);
        QVERIFY(!loader.isRunning());
        QCOMPARE(loader.overview(), overview);
        QCOMPARE(loader.fitCount(), 2);
    }

    void anotherDatasetReplacesARunningFit()
    {
        FeatureOverviewLoader loader;
        QSignalSpy ready(&loader, &FeatureOverviewLoader::ready);
        loader.setDataset(m_first, QStringLiteral("first"));
        loader.setDataset(m_second, QStringLiteral("second"));
        QTRY_VERIFY_WITH_TIMEOUT(!loader.isRunning() && loader.overview(), 30000);
        QTest::qWait(100);
        // Only the dataset asked for last reports.
        QCOMPARE(ready.count(), 1);
        QCOMPARE(int(loader.overview()->tracks.size()), m_second->size());
        loader.clear();
        QVERIFY(!loader.overview());
    }

    void fitsARealRoboCasaTask()
    {
        const QString path = QStringLiteral(FS_SHARED_DATA_DIR "/pi05-robocasa/PnPCabToCounter.h5");
        if (!QFileInfo::exists(path))
            QSKIP("the shared pi0.5 RoboCasa data is not here");
        FeatureOverviewLoader loader;
        QSignalSpy ready(&loader, &FeatureOverviewLoader::ready);
        loader.setDataset(openRolloutDataset(path), QStringLiteral("robocasa"));
        QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, 60000);
        const auto overview = loader.overview();
        QCOMPARE(overview->components.dimension(), 1024);
        QCOMPARE(overview->components.count(), 8);
        QCOMPARE(overview->signalNames.size(), 10);
        QVERIFY(overview->signalNames.contains(QStringLiteral("chunk_mse")));
        QCOMPARE(overview->sampledTrajectories, 50);
        for (const FeatureTrack &track : overview->tracks)
            QVERIFY2(track.problem.isEmpty() && track.components.cols() == 8, qPrintable(track.problem));
    }
};

QTEST_MAIN(TestFeatureOverviewLoader)
#include "tst_featureoverviewloader.moc"
