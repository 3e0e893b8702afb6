#include "testfiles.h"

#include "data/dataerror.h"
#include "data/datasetconversion.h"
#include "data/hdf5dataset.h"
#include "data/videoframereader.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <thread>

#include "data/rolloutwriter.h"

using namespace failurespot;

class TestHdf5Dataset : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    testfiles::Sample m_sample = testfiles::makeSample();
    QString m_path;

    void compareWithSample(const RolloutDataset &dataset)
    {
        QCOMPARE(dataset.size(), 3);
        for (const auto &written : m_sample.trajectories) {
            const int index = dataset.indexOf(written.key);
            QVERIFY2(index >= 0, qPrintable(written.key));
            const TrajectoryData &expected = m_sample.data[size_t(&written - m_sample.trajectories.data())];
            const TrajectoryData got = dataset.loadTrajectory(index);
            QCOMPARE(got.features, expected.features);
            QCOMPARE(got.chunks, expected.chunks);
            QCOMPARE(got.actions, expected.actions);
            QCOMPARE(got.envStep, expected.envStep);
            QCOMPARE(got.signals.at(QStringLiteral("chunk_mse")), expected.signals.at(QStringLiteral("chunk_mse")));
        }
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_path = testfiles::writeSample(m_dir.filePath(QStringLiteral("sample.h5")), m_sample);
        QVERIFY(!QFile::exists(m_path + QStringLiteral(".partial")));
    }

    void metadata()
    {
        Hdf5Dataset dataset(m_path);
        const DatasetInfo &info = dataset.info();
        QVERIFY(dataset.isNative());
        QCOMPARE(info.format, QStringLiteral("failurespot-rollouts"));
        QCOMPARE(info.formatVersion, 1);
        QCOMPARE(info.policy, QStringLiteral("pi0"));
        QCOMPARE(info.chunkSize, 4);
        QCOMPARE(info.execSteps, 2);
        QCOMPARE(info.actionDim, 7);
        QCOMPARE(info.featureDim, 8);
        QCOMPARE(info.envArgs, m_sample.info.envArgs);
        QCOMPARE(info.signalNames, QStringList{QStringLiteral("chunk_mse")});
    }

    void naturalOrderOfGroups()
    {
        Hdf5Dataset dataset(m_path);
        QStringList keys;
        for (const auto &t : dataset.trajectories())
            keys << t.key;
        QCOMPARE(keys, (QStringList{QStringLiteral("demo1"), QStringLiteral("demo_2"), QStringLiteral("demo_10")}));
    }

    void trajectoryAttributes()
    {
        Hdf5Dataset dataset(m_path);
        const TrajectoryInfo &t = dataset.trajectory(dataset.indexOf(QStringLiteral("demo_2")));
        QCOMPARE(t.taskId, 1);
        QCOMPARE(t.task, QStringLiteral("put the bowl on plate 1"));
        QCOMPARE(t.success, false);
        QVERIFY(t.hasSuccess);
        QVERIFY(t.hasGroundTruth);
        QCOMPARE(t.gtTDev, 2);
        QCOMPARE(t.gtTRec, -1);
        QCOMPARE(t.gtMode, QStringLiteral("stagnation"));
        QCOMPARE(t.numSamples, 10);
        QCOMPARE(t.numTimestamps, 5);
        QVERIFY(t.hasFeatures && t.hasChunks && t.hasActions);
        QCOMPARE(t.frameSource, FrameSource::InFile);
        QCOMPARE(t.frameWidth, 16);
        QVERIFY(t.problems.isEmpty());
    }

    void arraysRoundTrip()
    {
        Hdf5Dataset dataset(m_path);
        compareWithSample(dataset);
    }

    void framesRoundTrip()
    {
        Hdf5Dataset dataset(m_path);
        const int index = dataset.indexOf(QStringLiteral("demo_10"));
        QCOMPARE(dataset.frameCount(index), 12);
        for (int f : {0, 7, 11, 3}) {
            const cv::Mat frame = dataset.frame(index, f);
            QCOMPARE(frame.type(), CV_8UC3);
            QCOMPARE(frame.rows, 16);
            QVERIFY(std::memcmp(frame.data, m_sample.frames[0].data() + size_t(f) * 16 * 16 * 3, 16 * 16 * 3) == 0);
        }
        QVERIFY_THROWS_EXCEPTION(DataError, dataset.frame(index, 12));
    }

    void externalVideo()
    {
        const QString gif = QStringLiteral(FS_SHARED_DATA_DIR "/robot-videos/robomimic-franka/task_lift_real.gif");
        if (!QFile::exists(gif))
            QSKIP("../shared/data/robot-videos is absent: external-video test skipped");
        QTemporaryDir dir;
        QVERIFY(QFile::copy(gif, dir.filePath(QStringLiteral("lift.gif"))));
        VideoFrameReader reference(dir.filePath(QStringLiteral("lift.gif")));
        testfiles::Sample s = testfiles::makeSample();
        s.trajectories.resize(1);
        s.data.resize(1);
        s.frames.clear();
        TrajectoryData &d = s.data[0];
        const int n = reference.frameCount();
        d.actions = RowMatrixXf::Constant(n, 7, 0.1f);
        s.trajectories[0].frameSource = FrameSource::ExternalVideo;
        s.trajectories[0].frameLocation = QStringLiteral("lift.gif");
        const QString path = dir.filePath(QStringLiteral("video.h5"));
        {
            RolloutWriter writer(path, s.info);
            writer.writeTrajectory(s.trajectories[0], d);
            writer.finish();
        }
        Hdf5Dataset dataset(path);
        QCOMPARE(dataset.trajectory(0).frameSource, FrameSource::ExternalVideo);
        QCOMPARE(dataset.frameCount(0), n);
        for (int f : {n - 1, 0, n / 2, 1}) {
            const cv::Mat got = dataset.frame(0, f);
            QCOMPARE(cv::norm(got, reference.frame(f), cv::NORM_INF), 0.0);
        }
    }

    void conversionKeepsEverything()
    {
        Hdf5Dataset source(m_path);
        const QString copy = m_dir.filePath(QStringLiteral("copy.h5"));
        int reports = 0;
        const ConversionReport report = convertDataset(source, copy, {}, [&](long long, long long, const QString &) {
            ++reports;
            return true;
        });
        QCOMPARE(report.written, 3);
        QVERIFY(reports >= 3);
        Hdf5Dataset converted(copy);
        compareWithSample(converted);
        QCOMPARE(cv::norm(converted.frame(1, 5), source.frame(1, 5), cv::NORM_INF), 0.0);
    }

    void cancelledConversionLeavesNoFile()
    {
        Hdf5Dataset source(m_path);
        const QString target = m_dir.filePath(QStringLiteral("cancelled.h5"));
        QVERIFY_THROWS_EXCEPTION(Cancelled, convertDataset(source, target, {}, [](long long done, long long, const QString &) {
            return done < 1;
        }));
        QVERIFY(!QFile::exists(target));
        QVERIFY(!QFile::exists(target + QStringLiteral(".partial")));
    }

    void openedFromAnyThreadConcurrently()
    {
        Hdf5Dataset dataset(m_path);
        std::atomic<int> failures{0};
        auto work = [&] {
            for (int r = 0; r < 50; ++r) {
                try {
                    const TrajectoryData d = dataset.loadTrajectory(r % 3);
                    dataset.frame(r % 3, r % 10);
                    if (d.features.rows() == 0)
                        ++failures;
                } catch (...) {
                    ++failures;
                }
            }
        };
        std::thread a(work), b(work);
        a.join();
        b.join();
        QCOMPARE(failures.load(), 0);
    }
};

QTEST_GUILESS_MAIN(TestHdf5Dataset)
#include "tst_hdf5dataset.moc"
