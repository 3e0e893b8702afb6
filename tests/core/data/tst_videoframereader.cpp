#include "data/dataerror.h"
#include "data/videoframereader.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgproc.hpp>

#include <map>
#include <random>
#include <set>
#include <vector>

using failurespot::DataError;
using failurespot::VideoFrameReader;

namespace {

QString sharedDir()
{
    return QStringLiteral(FS_SHARED_DATA_DIR "/robot-videos");
}

bool sameFrame(const cv::Mat &a, const cv::Mat &b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// Seeded so a failure names indices that reproduce.
std::vector<int> randomIndices(int count)
{
    std::mt19937 rng(20240611u);
    std::vector<int> indices;
    for (int i = 0; i < 25; ++i)
        indices.push_back(int(rng() % unsigned(count)));
    return indices;
}

// Backward steps of one, a jump back to the start, and short forward hops (the grab path) mixed
// with a long one (the seek path), so every position-tracking branch is followed by a backward move.
std::vector<int> backwardIndices(int count)
{
    const int mid = count / 2;
    return {count - 1, count - 2, mid, mid + 4, mid + 3, mid + 12, mid + 11, 1, 0, 5, 2, 0};
}

// Frames decoded by a plain sequential cv::VideoCapture pass, the independent reference. Only the
// frames some test compares are kept: all frames of the AV1 videos would need ~1 GB.
struct Reference
{
    int sequentialCount = 0;
    std::map<int, cv::Mat> frames;
};

Reference decodeReference(const QString &path, const std::set<int> &wanted)
{
    Reference ref;
    cv::VideoCapture capture(QFile::encodeName(path).toStdString(), cv::CAP_FFMPEG);
    cv::Mat bgr;
    while (capture.read(bgr)) {
        if (wanted.count(ref.sequentialCount)) {
            cv::Mat rgb;
            cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
            ref.frames[ref.sequentialCount] = rgb;
        }
        ++ref.sequentialCount;
    }
    return ref;
}

} // namespace

class TestVideoFrameReader : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void decodesEveryFile_data() { addFileRows(); }
    void decodesEveryFile();
    void frameCountMatchesSequentialRead_data() { addFileRows(); }
    void frameCountMatchesSequentialRead();
    void randomAccessMatchesSequential_data() { addFileRows(); }
    void randomAccessMatchesSequential();
    void backwardSeeks_data() { addFileRows(); }
    void backwardSeeks();
    void firstAndLastFrames_data() { addFileRows(); }
    void firstAndLastFrames();
    void outOfRangeIndex_data();
    void outOfRangeIndex();
    void unreadableFile_data();
    void unreadableFile();
    void countsFramesWhenContainerOverclaims();

private:
    void addFileRows();
    const Reference &reference(const QString &path, int frameCount);
    void readsLikeTheSequentialPass(const QString &path, std::vector<int> (*indices)(int), const char *what);

    std::map<QString, Reference> m_references;
    QTemporaryDir m_tempDir;
};

void TestVideoFrameReader::initTestCase()
{
    if (!QDir(sharedDir()).exists())
        QSKIP(qPrintable(QStringLiteral("shared video folder %1 is absent; these tests need the "
                                        "real robot videos").arg(sharedDir())));
    QVERIFY(m_tempDir.isValid());
}

void TestVideoFrameReader::addFileRows()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    const QString g1 = sharedDir() + QStringLiteral("/unitree-g1/");
    const QString franka = sharedDir() + QStringLiteral("/robomimic-franka/");
    QTest::newRow("g1 episode 1 (AV1)") << g1 + QStringLiteral("episode_000001.mp4") << 393 << 640 << 480;
    QTest::newRow("g1 episode 4 (AV1)") << g1 + QStringLiteral("episode_000004.mp4") << 357 << 640 << 480;
    QTest::newRow("g1 episode 29 (AV1)") << g1 + QStringLiteral("episode_000029.mp4") << 221 << 640 << 480;
    QTest::newRow("franka can (GIF)") << franka + QStringLiteral("task_can_real.gif") << 144 << 128 << 128;
    QTest::newRow("franka lift (GIF)") << franka + QStringLiteral("task_lift_real.gif") << 156 << 128 << 128;
}

// One sequential reference pass per file, shared by all tests, keeps the suite fast.
const Reference &TestVideoFrameReader::reference(const QString &path, int frameCount)
{
    auto it = m_references.find(path);
    if (it == m_references.end()) {
        std::set<int> wanted = {0, frameCount - 1};
        for (int i : randomIndices(frameCount))
            wanted.insert(i);
        for (int i : backwardIndices(frameCount))
            wanted.insert(i);
        it = m_references.emplace(path, decodeReference(path, wanted)).first;
    }
    return it->second;
}

void TestVideoFrameReader::decodesEveryFile()
{
    QFETCH(QString, path);
    QFETCH(int, frames);
    QFETCH(int, width);
    QFETCH(int, height);

    VideoFrameReader reader(path);
    QCOMPARE(reader.path(), path);
    QCOMPARE(reader.frameCount(), frames);
    QCOMPARE(reader.width(), width);
    QCOMPARE(reader.height(), height);
    QVERIFY(reader.fps() > 0.0);

    const cv::Mat first = reader.frame(0);
    QCOMPARE(first.type(), CV_8UC3);
    QCOMPARE(first.cols, width);
    QCOMPARE(first.rows, height);
    QVERIFY(first.u != nullptr && first.u->refcount == 1);

    // Owning: later reads must not overwrite a frame already handed out.
    const cv::Mat copy = first.clone();
    reader.frame(1);
    reader.frame(2);
    QVERIFY(sameFrame(first, copy));
}

void TestVideoFrameReader::frameCountMatchesSequentialRead()
{
    QFETCH(QString, path);
    QFETCH(int, frames);

    VideoFrameReader reader(path);
    const Reference &ref = reference(path, reader.frameCount());
    QCOMPARE(reader.frameCount(), ref.sequentialCount);
    QCOMPARE(reader.frameCount(), frames);

    // Every index decodes when read in order through the reader, and matches where kept.
    for (int i = 0; i < reader.frameCount(); ++i) {
        const cv::Mat frame = reader.frame(i);
        const auto kept = ref.frames.find(i);
        if (kept != ref.frames.end())
            QVERIFY2(sameFrame(frame, kept->second), qPrintable(QStringLiteral("frame %1").arg(i)));
    }
}

// Reads the frames `indices(frameCount)` names, in that order, and compares each with the
// sequential pass; `what` names a frame that differs (%1: its index).
void TestVideoFrameReader::readsLikeTheSequentialPass(const QString &path, std::vector<int> (*indices)(int), const char *what)
{
    VideoFrameReader reader(path);
    const Reference &ref = reference(path, reader.frameCount());
    for (int i : indices(reader.frameCount()))
        QVERIFY2(sameFrame(reader.frame(i), ref.frames.at(i)), qPrintable(QString::fromLatin1(what).arg(i)));
}

void TestVideoFrameReader::randomAccessMatchesSequential()
{
    QFETCH(QString, path);
    readsLikeTheSequentialPass(path, randomIndices, "random access to frame %1");
}

void TestVideoFrameReader::backwardSeeks()
{
    QFETCH(QString, path);
    readsLikeTheSequentialPass(path, backwardIndices, "frame %1 in the backward sequence");
}

void TestVideoFrameReader::firstAndLastFrames()
{
    QFETCH(QString, path);

    VideoFrameReader reader(path);
    const int last = reader.frameCount() - 1;
    const Reference &ref = reference(path, reader.frameCount());
    QVERIFY2(sameFrame(reader.frame(last), ref.frames.at(last)), "last frame first");
    QVERIFY2(sameFrame(reader.frame(0), ref.frames.at(0)), "then the first frame");
    QVERIFY2(sameFrame(reader.frame(last), ref.frames.at(last)), "last frame again");
}

void TestVideoFrameReader::outOfRangeIndex_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("offsetFromCount"); // index = frameCount + offset, or offset if negative
    const QString mp4 = sharedDir() + QStringLiteral("/unitree-g1/episode_000029.mp4");
    const QString gif = sharedDir() + QStringLiteral("/robomimic-franka/task_lift_real.gif");
    QTest::newRow("mp4 index -1") << mp4 << -1;
    QTest::newRow("mp4 index == frameCount") << mp4 << 0;
    QTest::newRow("mp4 index far past the end") << mp4 << 100000;
    QTest::newRow("gif index == frameCount") << gif << 0;
    QTest::newRow("gif index -1") << gif << -1;
}

void TestVideoFrameReader::outOfRangeIndex()
{
    QFETCH(QString, path);
    QFETCH(int, offsetFromCount);

    VideoFrameReader reader(path);
    const int index = offsetFromCount < 0 ? offsetFromCount : reader.frameCount() + offsetFromCount;
    try {
        reader.frame(index);
        QFAIL("expected a DataError");
    } catch (const DataError &e) {
        QCOMPARE(e.file(), path);
        QCOMPARE(e.field(), QStringLiteral("video"));
        QVERIFY2(e.text().contains(path), qPrintable(e.text()));
        QVERIFY2(e.message().contains(QStringLiteral("0 to %1").arg(reader.frameCount() - 1)),
                 qPrintable(e.text()));
    }
    // A rejected index must not disturb the reader.
    QCOMPARE(reader.frame(0).type(), CV_8UC3);
}

void TestVideoFrameReader::unreadableFile_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("expected");

    const QString garbage = m_tempDir.filePath(QStringLiteral("garbage.mp4"));
    QFile file(garbage);
    QVERIFY(file.open(QIODevice::WriteOnly));
    std::mt19937 rng(7u);
    QByteArray bytes(64 * 1024, Qt::Uninitialized);
    for (char &b : bytes)
        b = char(rng() & 0xff);
    file.write(bytes);
    file.close();

    const QString empty = m_tempDir.filePath(QStringLiteral("empty.mp4"));
    QFile emptyFile(empty);
    QVERIFY(emptyFile.open(QIODevice::WriteOnly));
    emptyFile.close();

    QTest::newRow("missing file") << m_tempDir.filePath(QStringLiteral("missing.mp4"))
                                  << QStringLiteral("file does not exist");
    QTest::newRow("garbage bytes named .mp4") << garbage << QStringLiteral("cannot open");
    QTest::newRow("empty file named .mp4") << empty << QStringLiteral("cannot open");
    QTest::newRow("directory") << m_tempDir.path() << QStringLiteral("not a regular file");
}

void TestVideoFrameReader::unreadableFile()
{
    QFETCH(QString, path);
    QFETCH(QString, expected);
    try {
        VideoFrameReader reader(path);
        QFAIL("expected a DataError");
    } catch (const DataError &e) {
        QCOMPARE(e.file(), path);
        QCOMPARE(e.field(), QStringLiteral("video"));
        QVERIFY(e.trajectory().isEmpty());
        QVERIFY2(e.text().contains(path), qPrintable(e.text()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.text()));
    }
}

// A truncated AVI still claims all frames in its header: the reader must notice that the claimed
// last frame is missing and count the frames that really decode.
void TestVideoFrameReader::countsFramesWhenContainerOverclaims()
{
    const QString full = m_tempDir.filePath(QStringLiteral("full.avi"));
    const QString truncated = m_tempDir.filePath(QStringLiteral("truncated.avi"));
    {
        cv::VideoWriter writer(QFile::encodeName(full).toStdString(), cv::CAP_OPENCV_MJPEG,
                               cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
        QVERIFY(writer.isOpened());
        for (int i = 0; i < 40; ++i)
            writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 6, 255 - i * 6, (i * 37) % 256)));
    }
    QFile source(full);
    QVERIFY(source.open(QIODevice::ReadOnly));
    const QByteArray bytes = source.readAll();
    QFile target(truncated);
    QVERIFY(target.open(QIODevice::WriteOnly));
    target.write(bytes.left(bytes.size() / 2));
    target.close();

    cv::VideoCapture raw(QFile::encodeName(truncated).toStdString(), cv::CAP_FFMPEG);
    QCOMPARE(int(raw.get(cv::CAP_PROP_FRAME_COUNT)), 40); // the premise: the header overclaims

    VideoFrameReader reader(truncated);
    const Reference ref = decodeReference(truncated, {});
    QVERIFY(ref.sequentialCount > 0 && ref.sequentialCount < 40);
    QCOMPARE(reader.frameCount(), ref.sequentialCount);
    QCOMPARE(reader.frame(reader.frameCount() - 1).type(), CV_8UC3);
    QVERIFY_THROWS_EXCEPTION(DataError, reader.frame(reader.frameCount()));
}

QTEST_GUILESS_MAIN(TestVideoFrameReader)
#include "tst_videoframereader.moc"
