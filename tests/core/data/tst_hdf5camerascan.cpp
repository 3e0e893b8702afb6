#include "data/dataerror.h"
#include "data/hdf5dataset.h"
#include "data/rolloutwriter.h"
#include "data/videoframereader.h"

#include <H5Cpp.h>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <vector>

using namespace failurespot;

namespace {

constexpr int kSteps = 10;

// One dataset under obs/ in a plain robomimic/LIBERO file: "name/frames/channels/type", where
// channels 0 means a (frames, 3) vector such as an end-effector position, and type is u8 or f32.
// Pixel value of frame f of the i-th spec is 10 * i + f, so a test can tell cameras apart.
void writeObs(H5::Group &obs, const QString &spec, int i)
{
    const QStringList p = spec.split(u'/');
    const std::string name = p[0].toStdString();
    const hsize_t frames = p[1].toULongLong(), channels = p[2].toULongLong(), h = 4, w = 5;
    const bool u8 = p[3] == QLatin1String("u8");
    std::vector<hsize_t> dims = channels == 0 ? std::vector<hsize_t>{frames, 3} : std::vector<hsize_t>{frames, h, w, channels};
    hsize_t total = 1;
    for (hsize_t d : dims)
        total *= d;
    const hsize_t perFrame = total / frames;
    H5::DataSpace space(int(dims.size()), dims.data());
    if (u8) {
        std::vector<unsigned char> values(total);
        for (hsize_t k = 0; k < total; ++k)
            values[k] = (unsigned char)(10 * i + int(k / perFrame));
        obs.createDataSet(name, H5::PredType::NATIVE_UINT8, space).write(values.data(), H5::PredType::NATIVE_UINT8);
    } else {
        std::vector<float> values(total, 0.5f);
        obs.createDataSet(name, H5::PredType::NATIVE_FLOAT, space).write(values.data(), H5::PredType::NATIVE_FLOAT);
    }
}

QString writePlainFile(const QTemporaryDir &dir, const QStringList &obsSpecs)
{
    const QString path = dir.filePath(QStringLiteral("plain.hdf5"));
    H5::H5File file(QFile::encodeName(path).toStdString(), H5F_ACC_TRUNC);
    H5::Group demo = file.createGroup("data").createGroup("demo_0");
    const hsize_t actionDims[2] = {kSteps, 7};
    std::vector<float> actions(kSteps * 7, 0.1f);
    demo.createDataSet("actions", H5::PredType::NATIVE_FLOAT, H5::DataSpace(2, actionDims))
        .write(actions.data(), H5::PredType::NATIVE_FLOAT);
    H5::Group obs = demo.createGroup("obs");
    for (int i = 0; i < obsSpecs.size(); ++i)
        writeObs(obs, obsSpecs[i], i);
    return path;
}

QStringList list(const char *names)
{
    return QString::fromLatin1(names).split(u',', Qt::SkipEmptyParts);
}

} // namespace

// Every (N, h, w, 3) uint8 dataset under obs/ is a camera, the default first; external videos
// come from `video` and `video_<camera>`; the writer's cameras read back as written.
class TestHdf5CameraScan : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void discoversCameras_data()
    {
        QTest::addColumn<QStringList>("obs");
        QTest::addColumn<QStringList>("cameras");
        QTest::addColumn<QStringList>("sources"); // the obs spec index behind each camera
        QTest::addColumn<QString>("note");
        QTest::newRow("LIBERO: agentview and eye-in-hand")
            << list("eye_in_hand_rgb/10/3/u8,ee_pos/10/0/f32,agentview_rgb/10/3/u8,joint_states/10/0/f32")
            << list("agentview,eye_in_hand") << list("2,0") << QString();
        QTest::newRow("robomimic: agentview and robot0 eye-in-hand, depth ignored")
            << list("robot0_eye_in_hand_image/10/3/u8,agentview_depth/10/1/u8,agentview_image/10/3/u8,robot0_eef_pos/10/0/f32")
            << list("agentview,robot0_eye_in_hand") << list("2,0") << QString();
        QTest::newRow("no agentview: name order")
            << list("side_rgb/10/3/u8,front_rgb/10/3/u8") << list("front,side") << list("1,0") << QString();
        QTest::newRow("real setup: four cameras")
            << list("agentview_rgb/10/3/u8,wrist_left_rgb/10/3/u8,wrist_right_rgb/10/3/u8,overhead_rgb/10/3/u8")
            << list("agentview,overhead,wrist_left,wrist_right") << list("0,3,1,2") << QString();
        QTest::newRow("extra camera with the wrong frame count is left out")
            << list("agentview_rgb/10/3/u8,eye_in_hand_rgb/9/3/u8") << list("agentview") << list("0")
            << QStringLiteral("'obs/eye_in_hand_rgb': not read as a camera: 9 frames");
        QTest::newRow("float image is not a camera")
            << list("agentview_rgb/10/3/u8,eye_in_hand_rgb/10/3/f32") << list("agentview") << list("0")
            << QStringLiteral("'obs/eye_in_hand_rgb': not read as a camera: wrong dtype");
        QTest::newRow("no images") << list("ee_pos/10/0/f32") << QStringList() << QStringList() << QString();
    }

    void discoversCameras()
    {
        QFETCH(QStringList, obs);
        QFETCH(QStringList, cameras);
        QFETCH(QStringList, sources);
        QFETCH(QString, note);
        QTemporaryDir dir;
        const QString path = writePlainFile(dir, obs);
        Hdf5Dataset dataset(path);
        const TrajectoryInfo &t = dataset.trajectory(0);
        QVERIFY2(t.problems.isEmpty(), qPrintable(t.problems.join(u'\n')));
        QCOMPARE(dataset.cameraNames(0), cameras);
        QCOMPARE(dataset.info().cameraNames, cameras);
        QCOMPARE(dataset.cameraCount(0), int(cameras.size()));
        if (!note.isEmpty())
            QVERIFY2(t.notes.join(u'\n').contains(note), qPrintable(t.notes.join(u'\n')));
        if (cameras.isEmpty()) {
            QCOMPARE(t.frameSource, FrameSource::None);
            QCOMPARE(dataset.frameCount(0), 0);
            QVERIFY_THROWS_EXCEPTION(DataError, dataset.frame(0, 0));
            return;
        }
        // The default-camera fields and calls are camera 0.
        QCOMPARE(t.frameSource, FrameSource::InFile);
        QCOMPARE(t.frameLocation, t.cameras[0].location);
        QCOMPARE(t.frameWidth, 5);
        QCOMPARE(t.frameHeight, 4);
        QCOMPARE(dataset.frame(0, 3).at<cv::Vec3b>(0, 0), dataset.frame(0, 0, 3).at<cv::Vec3b>(0, 0));
        for (int c = 0; c < cameras.size(); ++c) {
            QCOMPARE(dataset.frameCount(0, c), kSteps);
            for (int f : {0, 3, kSteps - 1}) {
                const cv::Mat frame = dataset.frame(0, c, f);
                QCOMPARE(frame.rows, 4);
                QCOMPARE(frame.cols, 5);
                QCOMPARE(int(frame.at<cv::Vec3b>(3, 4)[2]), 10 * sources[c].toInt() + f);
            }
        }
        QVERIFY_THROWS_EXCEPTION(DataError, dataset.frame(0, int(cameras.size()), 0));
    }

    void writerCamerasReadBack()
    {
        QTemporaryDir dir;
        DatasetInfo info;
        info.policy = QStringLiteral("test");
        TrajectoryInfo t;
        t.key = QStringLiteral("demo_0");
        t.numSamples = kSteps;
        TrajectoryData d;
        d.actionDim = 7;
        d.actions = RowMatrixXf::Constant(kSteps, 7, 0.2f);
        std::vector<unsigned char> agent(kSteps * 6 * 6 * 3, 11), wrist(kSteps * 6 * 6 * 3, 99);
        const QString path = dir.filePath(QStringLiteral("cameras.h5"));
        {
            RolloutWriter writer(path, info);
            writer.writeTrajectory(t, d, {{QStringLiteral("agentview"), {agent.data(), kSteps, 6, 6}},
                                          {QStringLiteral("wrist"), {wrist.data(), kSteps, 6, 6}}});
            // A camera name the group cannot hold is refused with the field named.
            try {
                t.key = QStringLiteral("demo_1");
                writer.writeTrajectory(t, d, {{QStringLiteral("a/b"), {agent.data(), kSteps, 6, 6}}});
                QFAIL("a camera name with '/' was accepted");
            } catch (const DataError &e) {
                QVERIFY2(e.text().contains(QStringLiteral("obs/a/b_rgb")), qPrintable(e.text()));
            }
            writer.finish();
        }
        Hdf5Dataset dataset(path);
        QCOMPARE(dataset.size(), 1);
        QCOMPARE(dataset.cameraNames(0), list("agentview,wrist"));
        QCOMPARE(dataset.trajectory(0).frameLocation, QStringLiteral("obs/agentview_rgb"));
        QCOMPARE(int(dataset.frame(0, 0, 4).at<cv::Vec3b>(2, 2)[1]), 11);
        QCOMPARE(int(dataset.frame(0, 1, 4).at<cv::Vec3b>(2, 2)[1]), 99);
    }

    void externalVideoPerCamera()
    {
        const QString gif = QStringLiteral(FS_SHARED_DATA_DIR "/robot-videos/robomimic-franka/task_lift_real.gif");
        if (!QFile::exists(gif))
            QSKIP("../shared/data/robot-videos is absent: external-video cameras not tested");
        QTemporaryDir dir;
        QVERIFY(QFile::copy(gif, dir.filePath(QStringLiteral("lift.gif"))));
        QVERIFY(QFile::copy(gif, dir.filePath(QStringLiteral("wrist.gif"))));
        VideoFrameReader reference(dir.filePath(QStringLiteral("lift.gif")));
        const int n = reference.frameCount();
        DatasetInfo info;
        info.policy = QStringLiteral("test");
        TrajectoryInfo t;
        t.key = QStringLiteral("demo_0");
        t.numSamples = n;
        t.frameSource = FrameSource::ExternalVideo;
        t.frameLocation = QStringLiteral("lift.gif");
        t.cameras = {{QStringLiteral("video"), FrameSource::ExternalVideo, QStringLiteral("lift.gif"), 0, 0, {}},
                     {QStringLiteral("wrist"), FrameSource::ExternalVideo, QStringLiteral("wrist.gif"), 0, 0, {}}};
        TrajectoryData d;
        d.actionDim = 7;
        d.actions = RowMatrixXf::Constant(n, 7, 0.2f);
        const QString path = dir.filePath(QStringLiteral("videos.h5"));
        {
            RolloutWriter writer(path, info);
            writer.writeTrajectory(t, d);
            writer.finish();
        }
        Hdf5Dataset dataset(path);
        QCOMPARE(dataset.cameraNames(0), list("video,wrist"));
        QCOMPARE(dataset.trajectory(0).cameras[1].field, QStringLiteral("@video_wrist"));
        for (int c = 0; c < 2; ++c) {
            QCOMPARE(dataset.frameCount(0, c), n);
            QCOMPARE(cv::norm(dataset.frame(0, c, n / 2), reference.frame(n / 2), cv::NORM_INF), 0.0);
        }
        // A missing video for a further camera fails that camera, naming its attribute.
        QVERIFY(QFile::remove(dir.filePath(QStringLiteral("wrist.gif"))));
        Hdf5Dataset broken(path);
        QVERIFY(broken.trajectory(0).notes.join(u'\n').contains(QStringLiteral("@video_wrist")));
        QCOMPARE(broken.frameCount(0, 0), n);
        try {
            broken.frame(0, 1, 0);
            QFAIL("a missing video was read");
        } catch (const DataError &e) {
            QVERIFY2(e.text().contains(QStringLiteral("@video_wrist")), qPrintable(e.text()));
        }
    }

    void nonStringVideoAttributeIsAProblem()
    {
        QTemporaryDir dir;
        const QString path = writePlainFile(dir, list("agentview_rgb/10/3/u8"));
        {
            H5::H5File file(QFile::encodeName(path).toStdString(), H5F_ACC_RDWR);
            H5::Group demo = file.openGroup("data/demo_0");
            const int value = 3;
            demo.createAttribute("video_wrist", H5::PredType::NATIVE_INT, H5::DataSpace(H5S_SCALAR))
                .write(H5::PredType::NATIVE_INT, &value);
        }
        Hdf5Dataset dataset(path);
        const QStringList problems = dataset.trajectory(0).problems;
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems.first().contains(QStringLiteral("@video_wrist")), qPrintable(problems.first()));
        QCOMPARE(dataset.cameraNames(0), list("agentview"));
    }
};

QTEST_GUILESS_MAIN(TestHdf5CameraScan)
#include "tst_hdf5camerascan.moc"
