#include "testfiles.h"

#include "data/dataerror.h"
#include "data/datasetfingerprint.h"
#include "data/rolloutcollection.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

// Several rollout files as one dataset: a folder of them or a comma-separated list. Keys are
// "<file>/<key>", arrays and frames come from the member, and files that disagree are refused
// with the member and the field named.
class TestRolloutCollection : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_folder;
    testfiles::Sample m_sample = testfiles::makeSample();

    // A sample whose task ids start at `firstTask`, as one file per task would have them.
    QString write(const QString &folder, const QString &name, testfiles::Sample s, int firstTask = 0)
    {
        QDir().mkpath(folder);
        for (size_t i = 0; i < s.trajectories.size(); ++i)
            s.trajectories[i].taskId = firstTask + int(i);
        return testfiles::writeSample(QDir(folder).filePath(name), s);
    }

    QString expectRefused(const QStringList &files)
    {
        try {
            openRolloutDataset(files.join(u','));
        } catch (const DataError &e) {
            return e.text();
        }
        return QString();
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_folder = m_dir.filePath(QStringLiteral("policy"));
        // task_10 before task_2 alphabetically; natural order puts task_2 first.
        write(m_folder, QStringLiteral("task_10.h5"), m_sample, 10);
        write(m_folder, QStringLiteral("task_2.hdf5"), m_sample, 2);
    }

    void folderOpensAsOneDataset()
    {
        const auto dataset = openRolloutDataset(m_folder);
        QCOMPARE(dataset->size(), 6);
        const DatasetInfo &info = dataset->info();
        QCOMPARE(info.path, m_folder);
        QCOMPARE(info.format, QStringLiteral("failurespot-rollouts collection"));
        QCOMPARE(info.chunkSize, 4);
        QCOMPARE(info.execSteps, 2);
        QCOMPARE(info.actionDim, 7);
        QCOMPARE(info.featureDim, 8);
        QCOMPARE(info.signalNames, QStringList{QStringLiteral("chunk_mse")});
        QVERIFY2(info.notes.join(u'\n').contains(QStringLiteral("2 files as one dataset (task_2, task_10)")), qPrintable(info.notes.join(u'\n')));
        QCOMPARE(dataset->trajectory(0).key, QStringLiteral("task_2/demo1"));
        QCOMPARE(dataset->trajectory(3).key, QStringLiteral("task_10/demo1"));
        QCOMPARE(dataset->trajectory(3).taskId, 12); // the file's own: demo1 was written third, task 10 + 2
        for (int i = 0; i < dataset->size(); ++i)
            QCOMPARE(dataset->trajectory(i).index, i);
    }

    void arraysAndFramesComeFromTheMember()
    {
        const auto dataset = openRolloutDataset(m_folder);
        const auto member = openRolloutDataset(QDir(m_folder).filePath(QStringLiteral("task_10.h5")));
        const int local = member->indexOf(QStringLiteral("demo_2"));
        const int index = dataset->indexOf(QStringLiteral("task_10/demo_2"));
        QVERIFY(local >= 0 && index >= 0);
        const TrajectoryData a = dataset->loadTrajectory(index), b = member->loadTrajectory(local);
        QCOMPARE(a.features, b.features);
        QCOMPARE(a.chunks, b.chunks);
        QCOMPARE(a.signals.at(QStringLiteral("chunk_mse")), b.signals.at(QStringLiteral("chunk_mse")));
        QCOMPARE(dataset->frameCount(index), member->frameCount(local));
        QCOMPARE(dataset->cameraNames(index), member->cameraNames(local));
        const cv::Mat fa = dataset->frame(index, 3), fb = member->frame(local, 3);
        QCOMPARE(cv::norm(fa, fb, cv::NORM_INF), 0.0);
    }

    void listInAnyOrderIsTheFolder()
    {
        const QString list = QDir(m_folder).filePath(QStringLiteral("task_10.h5")) + QStringLiteral(", ") +
                             QDir(m_folder).filePath(QStringLiteral("task_2.hdf5"));
        const auto fromList = openRolloutDataset(list);
        const auto fromFolder = openRolloutDataset(m_folder);
        QCOMPARE(fromList->info().path, list); // as given
        QCOMPARE(fromList->size(), fromFolder->size());
        for (int i = 0; i < fromList->size(); ++i)
            QCOMPARE(fromList->trajectory(i).key, fromFolder->trajectory(i).key);
        // Labels follow the content: the same files are the same dataset however they are named.
        QCOMPARE(datasetFingerprint(*fromList), datasetFingerprint(*fromFolder));
    }

    void fingerprintFollowsEveryMember()
    {
        const QString other = m_dir.filePath(QStringLiteral("other"));
        write(other, QStringLiteral("task_10.h5"), m_sample, 10);
        testfiles::Sample changed = m_sample;
        changed.data[2].features(0, 0) += 1.0f; // demo1, the first trajectory of the second file
        write(other, QStringLiteral("task_2.hdf5"), changed, 2);
        const QString mine = datasetFingerprint(*openRolloutDataset(m_folder));
        QCOMPARE(datasetFingerprint(*openRolloutDataset(m_folder)), mine); // stable
        QVERIFY(datasetFingerprint(*openRolloutDataset(other)) != mine);
        QVERIFY(datasetFingerprint(*openRolloutDataset(QDir(m_folder).filePath(QStringLiteral("task_2.hdf5")))) != mine);
    }

    void disagreeingFilesAreRefused_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("says");
        QTest::newRow("feature dim") << QStringLiteral("vla/features") << QStringLiteral("feature dim F = 6 here, but F = 8");
        QTest::newRow("chunk size") << QStringLiteral("/data@chunk_size") << QStringLiteral("chunk size H = 5 here, but H = 4");
        QTest::newRow("signals") << QStringLiteral("vla/signals") << QStringLiteral("signals (none) here, but chunk_mse");
        QTest::newRow("policy") << QStringLiteral("/data@policy") << QStringLiteral("policy openvla here, but pi0");
    }

    void disagreeingFilesAreRefused()
    {
        QFETCH(QString, field);
        QFETCH(QString, says);
        const QString folder = m_dir.filePath(QString::fromUtf8(QTest::currentDataTag()).replace(u' ', u'_'));
        const QString good = write(folder, QStringLiteral("a.h5"), m_sample);
        testfiles::Sample s = field == QLatin1String("vla/features") ? testfiles::makeSample(6) : m_sample;
        if (field == QLatin1String("vla/signals")) {
            s.info.signalNames.clear();
            for (auto &d : s.data)
                d.signals.clear();
        }
        if (field == QLatin1String("/data@policy"))
            s.info.policy = QStringLiteral("openvla");
        const QString bad = write(folder, QStringLiteral("b.h5"), s);
        if (field == QLatin1String("/data@chunk_size"))
            testfiles::setIntAttribute(bad, QStringLiteral("/data"), QStringLiteral("chunk_size"), 5);
        const QString error = expectRefused({good, bad});
        QVERIFY2(error.startsWith(bad + u':'), qPrintable(error)); // the member, not the list
        QVERIFY2(error.contains(QStringLiteral("field '%1'").arg(field)), qPrintable(error));
        QVERIFY2(error.contains(says), qPrintable(error));
    }

    void sameBaseNameIsRefused()
    {
        const QString a = write(m_dir.filePath(QStringLiteral("x")), QStringLiteral("run.h5"), m_sample);
        const QString b = write(m_dir.filePath(QStringLiteral("y")), QStringLiteral("run.h5"), m_sample);
        const QString error = expectRefused({a, b});
        QVERIFY2(error.contains(QStringLiteral("would collide")), qPrintable(error));
    }

    void missingMemberIsNamed()
    {
        const QString missing = m_dir.filePath(QStringLiteral("nope.h5"));
        const QString error = expectRefused({QDir(m_folder).filePath(QStringLiteral("task_10.h5")), missing});
        QVERIFY2(error.startsWith(missing + QStringLiteral(": no such file")), qPrintable(error));
    }

    void folderWithoutRolloutsFailsClearly()
    {
        const QString empty = m_dir.filePath(QStringLiteral("empty"));
        QDir().mkpath(empty);
        try {
            openRolloutDataset(empty);
            QFAIL("an empty folder opened");
        } catch (const DataError &e) {
            QVERIFY2(e.text().contains(QStringLiteral("holds no task_*.jsonl files")), qPrintable(e.text()));
        }
    }
};

QTEST_GUILESS_MAIN(TestRolloutCollection)
#include "tst_rolloutcollection.moc"
