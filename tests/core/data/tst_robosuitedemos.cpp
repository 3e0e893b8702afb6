#include "data/dataerror.h"
#include "data/naturalorder.h"
#include "data/rolloutdataset.h"

#include <QDir>
#include <QTest>

using namespace failurespot;

// Every real robosuite demo file must open as a plain robomimic file: actions-only
// trajectories, one timestamp per env step, H = K = 1, in natural order; states-only demos
// open with a note and no actions.
class TestRobosuiteDemos : public QObject
{
    Q_OBJECT

private:
    QDir m_dir{QStringLiteral(FS_SHARED_DATA_DIR "/robosuite-demos")};

private Q_SLOTS:
    void everyFileOpens_data()
    {
        QTest::addColumn<QString>("path");
        if (!m_dir.exists())
            return;
        for (const QString &name : m_dir.entryList({QStringLiteral("*.hdf5")}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(name)) << m_dir.filePath(name);
    }
    void everyFileOpens()
    {
        if (!m_dir.exists())
            QSKIP("../shared/data/robosuite-demos is absent: real robosuite files not tested");
        QFETCH(QString, path);
        std::unique_ptr<RolloutDataset> dataset;
        try {
            dataset = openRolloutDataset(path);
        } catch (const DataError &e) {
            QFAIL(qPrintable(e.text()));
        }
        QCOMPARE(dataset->info().format, QStringLiteral("robomimic"));
        QCOMPARE(dataset->info().chunkSize, 1);
        QCOMPARE(dataset->info().execSteps, 1);
        QVERIFY(dataset->size() > 0);
        for (int i = 1; i < dataset->size(); ++i)
            QVERIFY(!naturalLess(dataset->trajectory(i).key, dataset->trajectory(i - 1).key));
        for (const TrajectoryInfo &t : dataset->trajectories()) {
            QVERIFY2(t.problems.isEmpty(), qPrintable(t.problems.join(u'\n')));
            const TrajectoryData d = dataset->loadTrajectory(t.index);
            QCOMPARE(t.numTimestamps, t.numSamples);
            QCOMPARE(int(d.envStep.size()), t.numSamples);
            if (t.hasActions) {
                QCOMPARE(int(d.actions.rows()), t.numSamples);
                QVERIFY(d.actions.cols() == 6 || d.actions.cols() == 7 || d.actions.cols() > 0);
                QCOMPARE(d.chunks, d.actions); // each executed action is its own chunk
                QVERIFY(d.actions.allFinite());
            } else {
                // Zero-width actions are said once in the dataset's notes.
                QVERIFY2(!t.notes.isEmpty() || dataset->info().notes.join(u' ').contains(QStringLiteral("zero width")),
                         "a demo without actions must say so");
            }
        }
    }

    // Camera discovery on the real files: these demos carry states and actions but no images
    // (the shared data's README), so no dataset of theirs, states arrays included, may be taken
    // for a camera, and each trajectory must still open without problems.
    void camerasAreTheImageDatasetsOnly()
    {
        if (!m_dir.exists())
            QSKIP("../shared/data/robosuite-demos is absent: camera discovery on real files not tested");
        int trajectories = 0;
        for (const QString &name : m_dir.entryList({QStringLiteral("*.hdf5")}, QDir::Files)) {
            auto dataset = openRolloutDataset(m_dir.filePath(name));
            QVERIFY2(dataset->info().cameraNames.isEmpty(), qPrintable(name + u' ' + dataset->info().cameraNames.join(u',')));
            for (const TrajectoryInfo &t : dataset->trajectories()) {
                ++trajectories;
                QVERIFY(t.problems.isEmpty());
                QCOMPARE(dataset->cameraCount(t.index), 0);
                QCOMPARE(dataset->frameCount(t.index), 0);
                QCOMPARE(t.frameSource, FrameSource::None);
            }
        }
        QVERIFY(trajectories > 0);
    }

    void statesOnlyAndZeroWidthAreExplained()
    {
        if (!m_dir.exists())
            QSKIP("../shared/data/robosuite-demos is absent");
        int statesOnly = 0, zeroWidth = 0, withActions = 0;
        for (const QString &name : m_dir.entryList({QStringLiteral("*.hdf5")}, QDir::Files)) {
            auto dataset = openRolloutDataset(m_dir.filePath(name));
            for (const TrajectoryInfo &t : dataset->trajectories()) {
                withActions += t.hasActions;
                statesOnly += t.notes.join(u' ').contains(QStringLiteral("states only"));
                QVERIFY2(!t.notes.join(u' ').contains(QStringLiteral("zero width")), "said once per file, not per trajectory");
            }
            zeroWidth += dataset->info().notes.join(u' ').contains(QStringLiteral("zero width"));
        }
        QVERIFY(withActions > 0);
        QVERIFY2(statesOnly + zeroWidth > 0, "the shared demos include states-only and (N, 0) cases");
    }
};

QTEST_GUILESS_MAIN(TestRobosuiteDemos)
#include "tst_robosuitedemos.moc"
