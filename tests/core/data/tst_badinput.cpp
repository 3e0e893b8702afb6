#include "testfiles.h"

#include "data/dataerror.h"
#include "data/rolloutdataset.h"

#include <QFile>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>
#include <limits>

using namespace failurespot;
using Edit = std::function<void(const QString &file)>;
Q_DECLARE_METATYPE(Edit)

// Every malformed input must give a DataError that names the file, the trajectory and the
// field, at the stage where it can be found (opening reads metadata only; NaN and ordering are
// found when the arrays are read), and must never crash or stop the process.
class TestBadInput : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    int m_counter = 0;

    QString freshSample()
    {
        return testfiles::writeSample(m_dir.filePath(QStringLiteral("bad%1.h5").arg(++m_counter)),
                                      testfiles::makeSample());
    }

private Q_SLOTS:
    void rejected_data()
    {
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("stage"); // "open", "problem" (recorded at open), "load", "frame"
        QTest::addColumn<QString>("trajectory");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("words");

        const QString t = QStringLiteral("demo_2");
        auto path = [](const char *rest) { return QStringLiteral("/data/demo_2/") + QLatin1String(rest); };

        QTest::newRow("missing /data group") << Edit([](const QString &f) { testfiles::removeLink(f, QStringLiteral("/data")); })
                                             << "open" << QString() << "/data" << "missing group";
        QTest::newRow("not HDF5") << Edit([](const QString &f) { testfiles::writeBytes(f, "trajectory,t,p\n1,2,3\n"); })
                                  << "open" << QString() << QString() << "not an HDF5 file";
        QTest::newRow("truncated file") << Edit([](const QString &f) {
            QFile file(f);
            file.open(QIODevice::ReadWrite);
            file.resize(file.size() / 3);
        }) << "open" << QString() << QString() << "HDF5";
        QTest::newRow("K > H") << Edit([](const QString &f) { testfiles::setIntAttribute(f, QStringLiteral("/data"), QStringLiteral("exec_steps"), 9); })
                               << "open" << QString() << "/data@exec_steps" << "H >= K >= 1";
        QTest::newRow("unsupported version") << Edit([](const QString &f) { testfiles::setIntAttribute(f, QStringLiteral("/data"), QStringLiteral("fs_version"), 7); })
                                             << "open" << QString() << "/data@fs_version" << "version 7";
        QTest::newRow("features T differs from chunks T") << Edit([=](const QString &f) {
            testfiles::replaceFloatDataset(f, path("vla/features"), {4, 8}, std::vector<float>(32, 0.5f));
        }) << "problem" << t << "vla/action_chunks" << "T = 5";
        QTest::newRow("env_step T differs") << Edit([=](const QString &f) {
            testfiles::replaceIntDataset(f, path("vla/env_step"), {3}, {0, 2, 4});
        }) << "problem" << t << "vla/env_step" << "T = 3";
        QTest::newRow("features of wrong dtype") << Edit([=](const QString &f) {
            testfiles::replaceIntDataset(f, path("vla/features"), {5, 8}, std::vector<int>(40, 1));
        }) << "problem" << t << "vla/features" << "wrong dtype";
        QTest::newRow("frames of wrong dtype") << Edit([=](const QString &f) {
            testfiles::replaceFloatDataset(f, path("obs/agentview_rgb"), {10, 2, 2, 3}, std::vector<float>(120, 0.f));
        }) << "problem" << t << "obs/agentview_rgb" << "uint8";
        QTest::newRow("chunks of wrong rank") << Edit([=](const QString &f) {
            testfiles::replaceFloatDataset(f, path("vla/action_chunks"), {5, 28}, std::vector<float>(140, 0.f));
        }) << "problem" << t << "vla/action_chunks" << "(T, H, D)";
        QTest::newRow("missing env_step") << Edit([=](const QString &f) { testfiles::removeLink(f, path("vla/env_step")); })
                                          << "problem" << t << "vla/env_step" << "missing";
        QTest::newRow("num_samples disagrees") << Edit([](const QString &f) {
            testfiles::setIntAttribute(f, QStringLiteral("/data/demo_2"), QStringLiteral("num_samples"), 99);
        }) << "problem" << t << "@num_samples" << "99";
        QTest::newRow("t_rec before t_dev") << Edit([](const QString &f) {
            testfiles::setIntAttribute(f, QStringLiteral("/data/demo_2"), QStringLiteral("gt_t_rec"), 1);
        }) << "problem" << t << "@gt_t_rec" << "after gt_t_dev";
        QTest::newRow("task of wrong type") << Edit([](const QString &f) {
            testfiles::setIntAttribute(f, QStringLiteral("/data/demo_2"), QStringLiteral("task"), 3);
        }) << "problem" << t << "@task" << "string";
        QTest::newRow("NaN in features") << Edit([=](const QString &f) {
            std::vector<float> v(40, 0.25f);
            v[8 * 3 + 5] = std::numeric_limits<float>::quiet_NaN();
            testfiles::replaceFloatDataset(f, path("vla/features"), {5, 8}, v);
        }) << "load" << t << "vla/features" << "NaN at timestamp 3, column 5";
        QTest::newRow("Inf in actions") << Edit([=](const QString &f) {
            std::vector<float> v(70, 0.25f);
            v[7 * 9] = std::numeric_limits<float>::infinity();
            testfiles::replaceFloatDataset(f, path("actions"), {10, 7}, v);
        }) << "load" << t << "actions" << "Inf at env step 9";
        QTest::newRow("non-increasing env_step") << Edit([=](const QString &f) {
            testfiles::replaceIntDataset(f, path("vla/env_step"), {5}, {0, 2, 2, 6, 8});
        }) << "load" << t << "vla/env_step" << "not strictly increasing";
        QTest::newRow("env_step beyond N") << Edit([=](const QString &f) {
            testfiles::replaceIntDataset(f, path("vla/env_step"), {5}, {0, 2, 4, 6, 10});
        }) << "load" << t << "vla/env_step" << "outside [0, N = 10)";
        QTest::newRow("missing video") << Edit([=](const QString &f) {
            testfiles::removeLink(f, path("obs"));
            testfiles::setStringAttribute(f, QStringLiteral("/data/demo_2"), QStringLiteral("video"), QStringLiteral("nowhere.mp4"));
        }) << "frame" << t << "@video" << "nowhere.mp4";
        QTest::newRow("undecodable video") << Edit([=](const QString &f) {
            testfiles::removeLink(f, path("obs"));
            testfiles::writeBytes(QFileInfo(f).dir().filePath(QStringLiteral("garbage.mp4")), QByteArray(4096, 'x'));
            testfiles::setStringAttribute(f, QStringLiteral("/data/demo_2"), QStringLiteral("video"), QStringLiteral("garbage.mp4"));
        }) << "frame" << t << "@video" << "garbage.mp4";
    }

    void rejected()
    {
        QFETCH(Edit, edit);
        QFETCH(QString, stage);
        QFETCH(QString, trajectory);
        QFETCH(QString, field);
        QFETCH(QString, words);
        const QString file = freshSample();
        edit(file);

        QString text;
        std::unique_ptr<RolloutDataset> dataset;
        try {
            dataset = openRolloutDataset(file);
        } catch (const DataError &e) {
            text = e.text();
        }
        if (stage == QLatin1String("open")) {
            QVERIFY2(!dataset, "opening should have failed");
        } else {
            QVERIFY2(dataset, qPrintable(text));
            const int index = dataset->indexOf(trajectory);
            QVERIFY(index >= 0);
            const TrajectoryInfo &info = dataset->trajectory(index);
            if (stage == QLatin1String("problem")) {
                QVERIFY2(!info.problems.isEmpty(), "the problem should be found at open");
                text = info.problems.first();
                QVERIFY_THROWS_EXCEPTION(DataError, dataset->loadTrajectory(index));
            } else if (stage == QLatin1String("load")) {
                QVERIFY2(info.problems.isEmpty(), qPrintable(info.problems.join(u'\n')));
                try {
                    dataset->loadTrajectory(index);
                    QFAIL("loading should have failed");
                } catch (const DataError &e) {
                    text = e.text();
                }
            } else {
                try {
                    dataset->frame(index, 0);
                    QFAIL("reading a frame should have failed");
                } catch (const DataError &e) {
                    text = e.text();
                }
                // The arrays are still usable without the video.
                QCOMPARE(dataset->loadTrajectory(index).features.rows(), 5);
            }
            // The other trajectories stay usable.
            const int other = dataset->indexOf(QStringLiteral("demo_10"));
            QCOMPARE(dataset->loadTrajectory(other).features.rows(), 6);
        }
        QVERIFY2(text.contains(file), qPrintable(text));
        if (!trajectory.isEmpty())
            QVERIFY2(text.contains(QStringLiteral("trajectory '%1'").arg(trajectory)), qPrintable(text));
        if (!field.isEmpty())
            QVERIFY2(text.contains(QStringLiteral("field '%1'").arg(field)), qPrintable(text));
        QVERIFY2(text.contains(words), qPrintable(text));
    }

    void missingFile()
    {
        const QString file = m_dir.filePath(QStringLiteral("absent.h5"));
        try {
            openRolloutDataset(file);
            QFAIL("should have thrown");
        } catch (const DataError &e) {
            QVERIFY(e.text().contains(file));
        }
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "tst_badinput.moc"
