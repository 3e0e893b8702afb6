#include "data/dataerror.h"
#include "data/datasetconversion.h"
#include "data/parquet/columnarfile.h"
#include "data/rolloutdataset.h"
#include "lerobotfixture.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

using namespace failurespot;

// The LeRobot variants beyond the basic fixture of tst_lerobotdataset: the HuggingFace Image
// struct column, real AV1 video shared by episodes (v3.0), an episode without its video file,
// and what conversion keeps of them (unknown outcomes, referenced videos of a folder of datasets).
class TestLerobotVariants : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void imageStructColumnIsACamera_data();
    void imageStructColumnIsACamera();
    void av1SharedVideoFramesComeFromTheirOffset();
    void missingVideoNamesTheFile();
    void convertKeepsAnUnknownOutcomeUnknown();
    void folderOfDatasetsConvertsReferencingVideos();
};

namespace {

int greyAt(const cv::Mat &frame)
{
    return frame.at<cv::Vec3b>(8, 8)[0];
}

// Every frame of a video file decoded in order, with no seeking: the reference positions (RGB,
// as the dataset hands frames out; the decoder gives BGR).
std::vector<cv::Mat> decodeInOrder(const QString &path)
{
    cv::VideoCapture capture(QFile::encodeName(path).toStdString(), cv::CAP_FFMPEG);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (capture.read(frame)) {
        cv::Mat rgb;
        cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
        frames.push_back(rgb);
    }
    return frames;
}

bool identical(const cv::Mat &a, const cv::Mat &b)
{
    return a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0;
}

} // namespace

void TestLerobotVariants::imageStructColumnIsACamera_data()
{
    QTest::addColumn<int>("version");
    QTest::newRow("v2.1") << 2;
    QTest::newRow("v3.0") << 3;
}

// pyarrow writes a HuggingFace Image feature as struct{bytes: binary, path: string}: the frames
// are the PNG bytes of the `bytes` field, whatever `path` holds (a name, or null when embedded).
void TestLerobotVariants::imageStructColumnIsACamera()
{
    QFETCH(int, version);
    QTemporaryDir dir;
    lerobotfixture::Spec spec;
    spec.withVideo = false;
    spec.imageAsStruct = true;
    version == 2 ? lerobotfixture::writeV21(dir.path(), spec) : lerobotfixture::writeV30(dir.path(), spec);
    const auto d = openRolloutDataset(dir.path());
    QCOMPARE(d->info().cameraNames, QStringList{QStringLiteral("wrist")});
    for (int i = 0; i < d->size(); ++i) {
        const lerobotfixture::Episode &e = spec.episodes[size_t(i)];
        QCOMPARE(d->cameraCount(i), 1);
        QCOMPARE(d->frameCount(i), e.length);
        for (int f = 0; f < e.length; ++f) {
            const cv::Mat image = d->frame(i, 0, f);
            QCOMPARE(image.cols, 16);
            QCOMPARE(greyAt(image), lerobotfixture::frameGrey(e.index, f)); // PNG: exact
        }
    }
    // The struct's fields are columns of their own; the struct as one column is refused by name.
    const QString data = version == 2 ? dir.filePath(QStringLiteral("data/chunk-000/episode_000000.parquet"))
                                      : dir.filePath(QStringLiteral("data/chunk-000/file-000.parquet"));
    const auto file = parquet::openColumnarFile(data);
    const parquet::ColumnValues paths = file->readWholeColumn(QStringLiteral("observation.images.wrist.path"));
    QCOMPARE(QString::fromUtf8(paths.bytes[size_t(paths.offsets[0])]), QStringLiteral("frame_0.png"));
    QVERIFY(paths.isNull(1));
    try {
        file->readColumn(QStringLiteral("observation.images.wrist"), 0);
        QFAIL("a struct of two leaves read as one column");
    } catch (const DataError &e) {
        QVERIFY2(e.text().contains(QStringLiteral("unsupported parquet feature struct column with 2 leaves")), qPrintable(e.text()));
    }
}

// v3.0 with LeRobot's own codec: AV1 mp4 files that each hold several episodes. Every episode's
// frame f must be frame (the episode's first frame in the file + f) of the shared file, decoded
// in order without seeking; a frame from a neighbouring position would differ (the grey level
// moves by 7 per frame).
void TestLerobotVariants::av1SharedVideoFramesComeFromTheirOffset()
{
    QTemporaryDir dir;
    if (!lerobotfixture::canWriteAv1(dir.path()))
        QSKIP("OpenCV's FFmpeg backend here cannot encode AV1 (libaom, SVT-AV1 or rav1e): the AV1 fixture is not written");
    lerobotfixture::Spec spec;
    spec.av1Video = true;
    spec.withImage = false;
    lerobotfixture::writeV30(dir.path(), spec);
    const QString firstFile = dir.filePath(QStringLiteral("videos/observation.images.top/chunk-000/file-000.mp4"));
    {
        cv::VideoCapture probe(QFile::encodeName(firstFile).toStdString(), cv::CAP_FFMPEG);
        QCOMPARE(int(probe.get(cv::CAP_PROP_FOURCC)), cv::VideoWriter::fourcc('a', 'v', '0', '1'));
    }
    const auto d = openRolloutDataset(dir.path());
    std::map<QString, std::vector<cv::Mat>> files;
    std::map<QString, int> nextStart; // episodes are laid out in their files in index order
    int checked = 0;
    for (int i = 0; i < d->size(); ++i) {
        const lerobotfixture::Episode &e = spec.episodes[size_t(i)];
        const QString video = d->trajectory(i).cameras.at(0).location;
        QVERIFY(video.endsWith(QStringLiteral(".mp4")));
        if (!files.count(video))
            files[video] = decodeInOrder(video);
        const std::vector<cv::Mat> &sequence = files[video];
        const int start = nextStart[video];
        nextStart[video] += e.length;
        QVERIFY(int(sequence.size()) >= start + e.length);
        for (int f = 0; f < e.length; ++f) {
            const cv::Mat frame = d->frame(i, 0, f);
            const int at = start + f;
            QVERIFY2(identical(frame, sequence[size_t(at)]),
                     qPrintable(QStringLiteral("episode %1 frame %2 is not frame %3 of %4").arg(e.index).arg(f).arg(at).arg(video)));
            if (at > 0)
                QVERIFY(!identical(frame, sequence[size_t(at - 1)]));
            if (at + 1 < int(sequence.size()))
                QVERIFY(!identical(frame, sequence[size_t(at + 1)]));
            QVERIFY2(std::abs(greyAt(frame) - lerobotfixture::frameGrey(e.index, f)) <= 6,
                     qPrintable(QStringLiteral("episode %1 frame %2: grey %3, written %4").arg(e.index).arg(f).arg(greyAt(frame))
                                    .arg(lerobotfixture::frameGrey(e.index, f))));
            ++checked;
        }
    }
    QCOMPARE(files.size(), size_t(2)); // three episodes share the first file, the fourth has the second
    QCOMPARE(checked, 33);
}

// An episode whose video file is absent opens without that camera, and says which file is missing
// (what the workbench's frame view shows in place of frames).
void TestLerobotVariants::missingVideoNamesTheFile()
{
    QTemporaryDir dir;
    lerobotfixture::Spec spec;
    spec.withImage = false;
    lerobotfixture::writeV21(dir.path(), spec);
    const QString gone = dir.filePath(QStringLiteral("videos/chunk-000/observation.images.top/episode_000001.avi"));
    QVERIFY(QFile::remove(gone));
    const auto d = openRolloutDataset(dir.path());
    QCOMPARE(d->cameraCount(1), 0);
    QCOMPARE(d->trajectory(1).missingCameras,
             QStringList{QStringLiteral("camera top: the video file %1 is missing").arg(QFileInfo(gone).absoluteFilePath())});
    QVERIFY(d->trajectory(0).missingCameras.isEmpty());
    QCOMPARE(d->cameraCount(0), 1);

    if (!QDir(lerobotfixture::sharedLerobotG1()).exists())
        QSKIP("../shared/data/lerobot-g1 is absent: its missing videos are not checked");
    const auto real = openRolloutDataset(lerobotfixture::sharedLerobotG1());
    QCOMPARE(real->trajectory(0).missingCameras.size(), 1);
    QVERIFY2(real->trajectory(0).missingCameras.first().endsWith(
                 QStringLiteral("videos/chunk-000/observation.images.cam_high/episode_000000.mp4 is missing")),
             qPrintable(real->trajectory(0).missingCameras.first()));
    QVERIFY(real->trajectory(real->indexOf(QStringLiteral("episode_1"))).missingCameras.isEmpty());
}

// A LeRobot dataset without next.success, next.reward or a success field has no outcome: its
// native copy has none either (no `success` attribute), not a failure.
void TestLerobotVariants::convertKeepsAnUnknownOutcomeUnknown()
{
    QTemporaryDir dir;
    for (const bool withSuccess : {false, true}) {
        lerobotfixture::Spec spec;
        spec.withVideo = false;
        spec.withSuccess = withSuccess;
        const QString root = dir.filePath(withSuccess ? QStringLiteral("known") : QStringLiteral("unknown"));
        lerobotfixture::writeV21(root, spec);
        const auto source = openRolloutDataset(root);
        const QString out = root + QStringLiteral(".h5");
        QCOMPARE(convertDataset(*source, out).written, int(spec.episodes.size()));
        const auto copy = openRolloutDataset(out);
        for (int i = 0; i < copy->size(); ++i) {
            QCOMPARE(source->trajectory(i).hasSuccess, withSuccess);
            QCOMPARE(copy->trajectory(i).hasSuccess, withSuccess);
            if (withSuccess)
                QCOMPARE(copy->trajectory(i).success, spec.episodes[size_t(i)].success);
        }
    }
}

// A folder of LeRobot datasets converts as one dataset does: each episode's own video file is
// referenced (the copy's camera is that file), not copied as frames.
void TestLerobotVariants::folderOfDatasetsConvertsReferencingVideos()
{
    QTemporaryDir dir;
    lerobotfixture::Spec spec;
    spec.withImage = false;
    const QString folder = dir.filePath(QStringLiteral("labs"));
    lerobotfixture::writeV21(folder + QStringLiteral("/lab-a"), spec);
    lerobotfixture::writeV21(folder + QStringLiteral("/lab-b"), spec);
    const auto source = openRolloutDataset(folder);
    QCOMPARE(source->size(), 2 * int(spec.episodes.size()));
    const QString out = dir.filePath(QStringLiteral("labs.h5"));
    QCOMPARE(convertDataset(*source, out).written, source->size());
    const auto copy = openRolloutDataset(out);
    for (int i = 0; i < copy->size(); ++i) {
        const TrajectoryInfo &t = copy->trajectory(i);
        QCOMPARE(t.cameras.size(), size_t(1));
        QCOMPARE(t.cameras[0].source, FrameSource::ExternalVideo);
        QCOMPARE(QFileInfo(t.cameras[0].location).canonicalFilePath(),
                 QFileInfo(source->trajectory(i).cameras[0].location).canonicalFilePath());
        const int last = t.numSamples - 1;
        QCOMPARE(greyAt(copy->frame(i, 0, last)), greyAt(source->frame(i, 0, last)));
    }
}

QTEST_GUILESS_MAIN(TestLerobotVariants)
#include "tst_lerobotvariants.moc"
