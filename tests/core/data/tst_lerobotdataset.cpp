#include "data/dataerror.h"
#include "data/datasetconversion.h"
#include "data/datasetfingerprint.h"
#include "data/lerobotdataset.h"
#include "data/rolloutdataset.h"
#include "lerobotfixture.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace failurespot;

namespace {

QString errorOpening(const QString &path, const QString &features = QString())
{
    try {
        openRolloutDataset(path, features);
    } catch (const DataError &e) {
        return e.text();
    }
    return QString();
}

void checkFixture(const RolloutDataset &d, const lerobotfixture::Spec &spec)
{
    QCOMPARE(d.size(), int(spec.episodes.size()));
    QCOMPARE(d.info().format, QStringLiteral("lerobot"));
    QCOMPARE(d.info().featureFields, (QStringList{QStringLiteral("action"), QStringLiteral("observation.hidden"),
                                                  QStringLiteral("observation.state")}));
    QCOMPARE(d.info().actionDim, spec.actionWidth);
    QCOMPARE(d.info().cameraNames, (QStringList{QStringLiteral("top"), QStringLiteral("wrist")}));
    for (int i = 0; i < d.size(); ++i) {
        const lerobotfixture::Episode &e = spec.episodes[size_t(i)];
        const TrajectoryInfo &t = d.trajectory(i);
        QCOMPARE(t.key, QStringLiteral("episode_%1").arg(e.index));
        QCOMPARE(t.numSamples, e.length);
        QCOMPARE(t.taskId, e.taskIndex);
        QCOMPARE(t.task, spec.tasks[size_t(e.taskIndex)]);
        QVERIFY(t.hasSuccess);
        QCOMPARE(t.success, e.success);
        const TrajectoryData data = d.loadTrajectory(i);
        QCOMPARE(data.features.rows(), Eigen::Index(e.length));
        QCOMPARE(data.features.cols(), Eigen::Index(spec.actionWidth + spec.hiddenWidth + spec.stateWidth));
        for (int f = 0; f < e.length; ++f) {
            QCOMPARE(data.actions(f, 1), lerobotfixture::actionValue(e.index, f, 1));
            QCOMPARE(data.features(f, 0), lerobotfixture::actionValue(e.index, f, 0));
            QCOMPARE(data.features(f, spec.actionWidth + spec.hiddenWidth + 2), lerobotfixture::stateValue(e.index, f, 2));
        }
        // Both cameras in sync: frame f of the video (a time range of a shared file in v3.0)
        // and of the parquet image column show the same grey level.
        QCOMPARE(d.cameraCount(i), 2);
        for (int f : {0, e.length / 2, e.length - 1}) {
            const int grey = lerobotfixture::frameGrey(e.index, f);
            for (int camera = 0; camera < 2; ++camera) {
                const cv::Mat image = d.frame(i, camera, f);
                QCOMPARE(image.cols, 16);
                QVERIFY2(std::abs(int(image.at<cv::Vec3b>(8, 8)[0]) - grey) <= 6,
                         qPrintable(QStringLiteral("episode %1 frame %2 camera %3: %4, expected %5")
                                        .arg(e.index).arg(f).arg(camera).arg(image.at<cv::Vec3b>(8, 8)[0]).arg(grey)));
            }
        }
    }
}

void writeJson(const QString &path, const QJsonObject &o)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(o).toJson());
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestLerobotDataset : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void opensBothLayouts_data();
    void opensBothLayouts();
    void fingerprintSurvivesConversionToV30();
    void featuresOptionPicksOneColumn();
    void convertsReferencingEpisodeVideos();
    void folderOfDatasetsIsOneDataset();
    void badMetadataNamesFileAndField();
    void realDatasetMatchesItsOwnStatistics();
    void realDatasetVideos();
};

// v2.1 (one file per episode) and v3.0 (episodes sharing data and video files) of the same
// episodes read the same.
void TestLerobotDataset::opensBothLayouts_data()
{
    QTest::addColumn<int>("version");
    QTest::newRow("v2.1") << 2;
    QTest::newRow("v3.0") << 3;
}

void TestLerobotDataset::opensBothLayouts()
{
    QFETCH(int, version);
    QTemporaryDir dir;
    const lerobotfixture::Spec spec;
    version == 2 ? lerobotfixture::writeV21(dir.path(), spec) : lerobotfixture::writeV30(dir.path(), spec);
    const auto d = openRolloutDataset(dir.path());
    QCOMPARE(d->info().formatVersion, version);
    checkFixture(*d, spec);
    // What a file dialog hands over: the dataset's meta/info.json.
    QCOMPARE(openRolloutDataset(dir.filePath(QStringLiteral("meta/info.json")))->size(), int(spec.episodes.size()));
}

void TestLerobotDataset::fingerprintSurvivesConversionToV30()
{
    QTemporaryDir a, b;
    const lerobotfixture::Spec spec;
    lerobotfixture::writeV21(a.path(), spec);
    lerobotfixture::writeV30(b.path(), spec);
    const QString v21 = datasetFingerprint(*openRolloutDataset(a.path()));
    QCOMPARE(datasetFingerprint(*openRolloutDataset(a.path())), v21); // reopening
    QCOMPARE(datasetFingerprint(*openRolloutDataset(b.path())), v21);
    lerobotfixture::Spec other = spec;
    other.episodes[1].length += 1;
    QTemporaryDir c;
    lerobotfixture::writeV30(c.path(), other);
    QVERIFY(datasetFingerprint(*openRolloutDataset(c.path())) != v21);
}

void TestLerobotDataset::featuresOptionPicksOneColumn()
{
    QTemporaryDir dir;
    const lerobotfixture::Spec spec;
    lerobotfixture::writeV30(dir.path(), spec);
    const auto d = openRolloutDataset(dir.path(), QStringLiteral("observation.hidden"));
    QCOMPARE(d->info().featureDim, spec.hiddenWidth);
    const TrajectoryData data = d->loadTrajectory(3);
    QCOMPARE(data.features(4, 3), lerobotfixture::hiddenValue(3, 4, 3));
    QCOMPARE(data.actions(4, 0), lerobotfixture::actionValue(3, 4, 0)); // actions still read
    QVERIFY(errorOpening(dir.path(), QStringLiteral("observation.missing")).contains(QStringLiteral("features.observation.missing")));
    QVERIFY(errorOpening(dir.path(), QStringLiteral("observation.images.top")).contains(QStringLiteral("dtype video")));
}

// The native copy keeps v2.1's per-episode videos where they are (referenced, frame f = frame f)
// and copies the parquet image column's frames; v3.0's videos shared by episodes are copied.
void TestLerobotDataset::convertsReferencingEpisodeVideos()
{
    QTemporaryDir dir;
    const lerobotfixture::Spec spec;
    for (const bool v3 : {false, true}) {
        const QString root = dir.filePath(v3 ? QStringLiteral("v3") : QStringLiteral("v21"));
        v3 ? lerobotfixture::writeV30(root, spec) : lerobotfixture::writeV21(root, spec);
        const auto source = openRolloutDataset(root);
        const QString out = dir.filePath(v3 ? QStringLiteral("v3.h5") : QStringLiteral("v21.h5"));
        QCOMPARE(convertDataset(*source, out).written, int(spec.episodes.size()));
        const auto copy = openRolloutDataset(out);
        for (int i = 0; i < copy->size(); ++i) {
            QCOMPARE(copy->cameraCount(i), 2);
            int external = 0;
            for (const CameraInfo &c : copy->trajectory(i).cameras)
                external += c.source == FrameSource::ExternalVideo;
            // v3.0's fourth episode is alone in its files: its video is its own, so it is referenced too.
            QCOMPARE(external, v3 && i < 3 ? 0 : 1);
            const int last = spec.episodes[size_t(i)].length - 1;
            for (int camera = 0; camera < 2; ++camera)
                QVERIFY(std::abs(int(copy->frame(i, camera, last).at<cv::Vec3b>(8, 8)[0])
                                 - lerobotfixture::frameGrey(spec.episodes[size_t(i)].index, last)) <= 6);
            QCOMPARE(copy->loadTrajectory(i).features, source->loadTrajectory(i).features);
        }
    }
}

void TestLerobotDataset::folderOfDatasetsIsOneDataset()
{
    QTemporaryDir dir;
    lerobotfixture::Spec spec;
    spec.withVideo = false;
    lerobotfixture::writeV21(dir.filePath(QStringLiteral("lab-b")), spec);
    lerobotfixture::writeV30(dir.filePath(QStringLiteral("lab-a")), spec);
    const auto d = openRolloutDataset(dir.path());
    QCOMPARE(d->size(), 2 * int(spec.episodes.size()));
    QCOMPARE(d->trajectory(0).key, QStringLiteral("lab-a/episode_0"));
    QCOMPARE(d->trajectory(4).key, QStringLiteral("lab-b/episode_0"));
    QCOMPARE(d->loadTrajectory(5).features(2, 0), lerobotfixture::actionValue(1, 2, 0));
}

void TestLerobotDataset::badMetadataNamesFileAndField()
{
    QTemporaryDir dir;
    lerobotfixture::Spec spec;
    spec.withVideo = false;
    lerobotfixture::writeV21(dir.path(), spec);
    const QString infoPath = dir.filePath(QStringLiteral("meta/info.json"));
    const QJsonObject good = readJson(infoPath);

    QJsonObject noFps = good;
    noFps.remove(QStringLiteral("fps"));
    writeJson(infoPath, noFps);
    QVERIFY2(errorOpening(dir.path()).contains(infoPath + QStringLiteral(": field 'fps'")), qPrintable(errorOpening(dir.path())));

    QJsonObject badTemplate = good;
    badTemplate[QStringLiteral("data_path")] = QStringLiteral("data/{chunk}/episode_{episode_index:06d}.parquet");
    writeJson(infoPath, badTemplate);
    QVERIFY2(errorOpening(dir.path()).contains(QStringLiteral("field 'data_path'")), qPrintable(errorOpening(dir.path())));

    QFile broken(infoPath);
    QVERIFY(broken.open(QIODevice::WriteOnly | QIODevice::Truncate));
    broken.write("{\"codebase_version\": \"v2.1\", ");
    broken.close();
    QVERIFY(errorOpening(dir.path()).contains(QStringLiteral("is not a JSON object")));

    // A feature info.json promises but the data file lacks: the episode fails to load by name.
    QJsonObject extra = good;
    QJsonObject features = extra[QStringLiteral("features")].toObject();
    features[QStringLiteral("observation.velocity")] = QJsonObject{{QStringLiteral("dtype"), QStringLiteral("float32")},
                                                                   {QStringLiteral("shape"), QJsonArray{2}}};
    extra[QStringLiteral("features")] = features;
    writeJson(infoPath, extra);
    const auto d = openRolloutDataset(dir.path());
    try {
        d->loadTrajectory(0);
        QFAIL("a missing column loaded");
    } catch (const DataError &e) {
        QVERIFY2(e.text().contains(QStringLiteral("episode_000000.parquet: trajectory 'episode_0': field 'observation.velocity': no such column")),
                 qPrintable(e.text()));
    }
    // A missing data file is a problem of that episode only.
    writeJson(infoPath, good);
    QFile::remove(dir.filePath(QStringLiteral("data/chunk-000/episode_000002.parquet")));
    const auto partial = openRolloutDataset(dir.path());
    QVERIFY(!partial->trajectory(2).problems.isEmpty());
    QVERIFY(partial->trajectory(2).problems.first().contains(QStringLiteral("data file is missing")));
    QCOMPARE(partial->loadTrajectory(1).features.rows(), Eigen::Index(spec.episodes[1].length));
}

// LeRobot's own per-episode statistics (meta/episodes_stats.jsonl) against what this reader
// decodes: every feature's min, max and mean of every episode.
void TestLerobotDataset::realDatasetMatchesItsOwnStatistics()
{
    if (!QDir(lerobotfixture::sharedLerobotG1()).exists())
        QSKIP("../shared/data/lerobot-g1 is absent: the real LeRobot dataset is not checked");
    const auto opened = openRolloutDataset(lerobotfixture::sharedLerobotG1());
    const auto &d = dynamic_cast<const LerobotDataset &>(*opened);
    QCOMPARE(d.size(), 100);
    QFile lengths(lerobotfixture::sharedLerobotG1() + QStringLiteral("/meta/episodes.jsonl"));
    QVERIFY(lengths.open(QIODevice::ReadOnly));
    int i = 0;
    while (!lengths.atEnd()) {
        const QJsonObject e = QJsonDocument::fromJson(lengths.readLine()).object();
        QCOMPARE(d.trajectory(i).key, QStringLiteral("episode_%1").arg(e.value(QStringLiteral("episode_index")).toInt()));
        QCOMPARE(d.trajectory(i).numSamples, e.value(QStringLiteral("length")).toInt());
        QCOMPARE(d.trajectory(i).task, e.value(QStringLiteral("tasks")).toArray().first().toString());
        ++i;
    }
    QCOMPARE(i, 100);
    QFile stats(lerobotfixture::sharedLerobotG1() + QStringLiteral("/meta/episodes_stats.jsonl"));
    QVERIFY(stats.open(QIODevice::ReadOnly));
    int checked = 0;
    while (!stats.atEnd()) {
        const QJsonObject line = QJsonDocument::fromJson(stats.readLine()).object();
        const int index = d.indexOf(LerobotDataset::keyOf(line.value(QStringLiteral("episode_index")).toInt()));
        QVERIFY(index >= 0);
        const QJsonObject all = line.value(QStringLiteral("stats")).toObject();
        for (const QString &column : {QStringLiteral("observation.state"), QStringLiteral("action")}) {
            const RowMatrixXf rows = d.loadColumn(index, column);
            const QJsonObject s = all.value(column).toObject();
            const QJsonArray min = s.value(QStringLiteral("min")).toArray(), max = s.value(QStringLiteral("max")).toArray(),
                             mean = s.value(QStringLiteral("mean")).toArray();
            QCOMPARE(int(rows.cols()), min.size());
            for (int c = 0; c < int(rows.cols()); ++c) {
                const auto col = rows.col(c).cast<double>();
                QCOMPARE(float(col.minCoeff()), float(min[c].toDouble()));
                QCOMPARE(float(col.maxCoeff()), float(max[c].toDouble()));
                QVERIFY2(std::abs(col.mean() - mean[c].toDouble()) <= 1e-5 * (1 + std::abs(mean[c].toDouble())),
                         qPrintable(QStringLiteral("episode %1 %2[%3] mean %4, LeRobot says %5")
                                        .arg(index).arg(column).arg(c).arg(col.mean()).arg(mean[c].toDouble())));
            }
        }
        ++checked;
    }
    QCOMPARE(checked, 100);
}

void TestLerobotDataset::realDatasetVideos()
{
    if (!QDir(lerobotfixture::sharedLerobotG1()).exists())
        QSKIP("../shared/data/lerobot-g1 is absent: the real LeRobot dataset is not checked");
    const auto d = openRolloutDataset(lerobotfixture::sharedLerobotG1());
    QCOMPARE(d->info().cameraNames, QStringList{QStringLiteral("cam_high")});
    int withVideo = 0;
    for (const TrajectoryInfo &t : d->trajectories())
        withVideo += int(t.cameras.size());
    QCOMPARE(withVideo, 8);
    QCOMPARE(d->cameraCount(0), 0); // episode 0's video is absent: it opens without it, and says so
    QVERIFY(d->trajectory(0).notes.join(u' ').contains(QStringLiteral("no video file for camera cam_high")));
    QVERIFY(d->info().notes.join(u' ').contains(QStringLiteral("92 of 100 episodes lack some video files")));
    const int one = d->indexOf(QStringLiteral("episode_1"));
    QCOMPARE(d->cameraCount(one), 1);
    QCOMPARE(d->frameCount(one), d->trajectory(one).numSamples);
    for (int f : {0, 200, d->trajectory(one).numSamples - 1}) {
        const cv::Mat image = d->frame(one, f); // AV1, decoded through OpenCV's FFmpeg backend
        QCOMPARE(image.cols, 640);
        QCOMPARE(image.rows, 480);
    }
    QVERIFY(!d->trajectory(one).hasSuccess); // no outcome field: unknown
}

QTEST_GUILESS_MAIN(TestLerobotDataset)
#include "tst_lerobotdataset.moc"
