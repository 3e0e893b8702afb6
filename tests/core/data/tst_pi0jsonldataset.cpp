#include "data/dataerror.h"
#include "data/pi0jsonldataset.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace failurespot;

namespace {

const QString kRealDir = QStringLiteral(FS_SHARED_DATA_DIR "/pi0-libero10");

// Step k, statistic c has the value k + (c + 1) / 16: exact in binary, short in text, and
// unique in a line, so a row can edit one statistic of one step by plain text replacement.
QByteArray stepText(int k)
{
    QByteArray s = "{\"t\": " + QByteArray::number(k);
    const QStringList &names = Pi0JsonlDataset::featureNames();
    for (int c = 0; c < names.size(); ++c)
        s += ", \"" + names[c].toUtf8() + "\": " + QByteArray::number(k + (c + 1) / 16.0, 'g', 17);
    return s + '}';
}

QByteArray stepsText(int length)
{
    QByteArray s = "\"steps\": [";
    for (int k = 0; k < length; ++k)
        s += (k ? ", " : "") + stepText(k);
    return s + ']';
}

// The layout Python's json.dumps writes, as in the real files.
QByteArray goodLine(int episode, int task = 0, int length = 4)
{
    return "{\"episode_id\": " + QByteArray::number(episode) + ", \"task_id\": " + QByteArray::number(task)
           + ", \"task_description\": \"do it\", \"success\": true, \"length\": " + QByteArray::number(length)
           + ", " + stepsText(length) + '}';
}

void writeFile(const QString &path, const QByteArray &content)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    f.write(content);
}

struct Reference
{
    bool success = false;
    int length = 0;
    QJsonArray steps;
};

} // namespace

class Pi0JsonlDatasetTest : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void realFolder();
    void realSingleFile();
    void canOpen();
    void naturalFileOrder();
    void blankLinesAndCrlf();
    void noFramesAndBadIndex();
    void badLine_data();
    void badLine();
    void badDataset_data();
    void badDataset();
};

void Pi0JsonlDatasetTest::realFolder()
{
    if (!QFileInfo::exists(kRealDir + QStringLiteral("/task_0.jsonl")))
        QSKIP(qPrintable(QStringLiteral("real pi0 LIBERO-10 data not found at %1").arg(kRealDir)));

    // The reference, computed independently: every line of every file parsed completely.
    std::map<QString, Reference> reference;
    int referenceSuccesses = 0;
    for (int task = 0; task < 10; ++task) {
        QFile f(kRealDir + QStringLiteral("/task_%1.jsonl").arg(task));
        QVERIFY(f.open(QIODevice::ReadOnly));
        for (const QByteArray &line : f.readAll().split('\n')) {
            if (line.trimmed().isEmpty())
                continue;
            const QJsonObject o = QJsonDocument::fromJson(line).object();
            QVERIFY(!o.isEmpty());
            const QString key = QStringLiteral("task%1_ep%2").arg(o[QStringLiteral("task_id")].toInt())
                                    .arg(o[QStringLiteral("episode_id")].toInt());
            Reference &r = reference[key];
            r.success = o[QStringLiteral("success")].toBool();
            r.length = o[QStringLiteral("length")].toInt();
            r.steps = o[QStringLiteral("steps")].toArray();
            referenceSuccesses += r.success;
        }
    }

    QElapsedTimer timer;
    timer.start();
    const Pi0JsonlDataset ds(kRealDir);
    const qint64 openMs = timer.elapsed();
    qInfo("opening %s took %lld ms", qPrintable(kRealDir), openMs);
    QVERIFY2(openMs < 2000, "opening must read headers only");

    const DatasetInfo &info = ds.info();
    QCOMPARE(info.format, QStringLiteral("pi0-libero-jsonl"));
    QCOMPARE(info.policy, QStringLiteral("pi0"));
    QCOMPARE(info.chunkSize, 50);
    QCOMPARE(info.execSteps, 5);
    QCOMPARE(info.actionDim, 7);
    QCOMPARE(info.featureDim, 11);
    QCOMPARE(info.signalNames, (QStringList{QStringLiteral("chunk_mse"), QStringLiteral("action_norm")}));
    QVERIFY(!info.notes.isEmpty());
    const QStringList &names = Pi0JsonlDataset::featureNames();
    QCOMPARE(names.size(), 11);
    QCOMPARE(names.first(), QStringLiteral("action_norm"));
    QCOMPARE(names[1], QStringLiteral("chunk_mse"));
    QCOMPARE(names.last(), QStringLiteral("chunk_mse_mmd"));

    QCOMPARE(ds.size(), 500);
    QCOMPARE(int(reference.size()), 500);
    std::map<int, int> perTask;
    int successes = 0;
    for (const TrajectoryInfo &t : ds.trajectories()) {
        QVERIFY2(t.problems.isEmpty(), qPrintable(t.problems.join(u'\n')));
        QVERIFY2(reference.count(t.key), qPrintable(t.key));
        const Reference &r = reference.at(t.key);
        ++perTask[t.taskId];
        successes += t.success;
        QCOMPARE(t.index, int(&t - ds.trajectories().data()));
        QCOMPARE(t.success, r.success);
        QCOMPARE(t.numTimestamps, r.length);
        QCOMPARE(t.numSamples, r.length);
        QVERIFY(t.hasSuccess && t.hasFeatures && !t.hasChunks && !t.hasActions);
        QCOMPARE(t.frameSource, FrameSource::None);
        QVERIFY(!t.task.isEmpty());
        QCOMPARE(ds.indexOf(t.key), t.index);
    }
    QCOMPARE(successes, referenceSuccesses);
    QCOMPARE(int(perTask.size()), 10);
    for (const auto &[task, count] : perTask) {
        QVERIFY(task >= 0 && task < 10);
        QCOMPARE(count, 50);
    }
    QCOMPARE(ds.trajectory(0).key, QStringLiteral("task0_ep0"));
    QCOMPARE(ds.trajectory(499).taskId, 9); // files in natural order

    // Every trajectory loads and equals the JSON values.
    for (const TrajectoryInfo &t : ds.trajectories()) {
        const TrajectoryData d = ds.loadTrajectory(t.index);
        const Reference &r = reference.at(t.key);
        QCOMPARE(d.features.rows(), r.length);
        QCOMPARE(d.features.cols(), 11);
        QCOMPARE(int(d.envStep.size()), r.length);
        QCOMPARE(d.chunkSize, 50);
        QCOMPARE(d.actionDim, 7);
        QCOMPARE(d.chunks.size(), 0);
        QCOMPARE(d.actions.size(), 0);
        QCOMPARE(d.signals.size(), std::size_t(2));
        const Eigen::VectorXf &mse = d.signals.at(QStringLiteral("chunk_mse"));
        const Eigen::VectorXf &norm = d.signals.at(QStringLiteral("action_norm"));
        QCOMPARE(mse.size(), r.length);
        QCOMPARE(norm.size(), r.length);
        for (int k = 0; k < r.length; ++k) {
            const QJsonObject step = r.steps[k].toObject();
            QCOMPARE(d.envStep[k], k);
            for (int c = 0; c < names.size(); ++c)
                QCOMPARE(d.features(k, c), float(step[names[c]].toDouble()));
            QCOMPARE(mse[k], float(step[QStringLiteral("chunk_mse")].toDouble()));
            QCOMPARE(norm[k], float(step[QStringLiteral("action_norm")].toDouble()));
        }
    }
}

void Pi0JsonlDatasetTest::realSingleFile()
{
    const QString file = kRealDir + QStringLiteral("/task_3.jsonl");
    if (!QFileInfo::exists(file))
        QSKIP(qPrintable(QStringLiteral("real pi0 LIBERO-10 data not found at %1").arg(kRealDir)));
    QVERIFY(Pi0JsonlDataset::canOpen(file));
    const Pi0JsonlDataset ds(file);
    QCOMPARE(ds.size(), 50);
    for (const TrajectoryInfo &t : ds.trajectories()) {
        QCOMPARE(t.taskId, 3);
        QVERIFY(t.key.startsWith(QStringLiteral("task3_ep")));
    }
    const TrajectoryData d = ds.loadTrajectory(49);
    QCOMPARE(d.features.rows(), ds.trajectory(49).numTimestamps);
}

void Pi0JsonlDatasetTest::canOpen()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(!Pi0JsonlDataset::canOpen(dir.path()));
    writeFile(dir.filePath(QStringLiteral("task_0.jsonl")), goodLine(0));
    QVERIFY(Pi0JsonlDataset::canOpen(dir.path()));
    QVERIFY(Pi0JsonlDataset::canOpen(dir.filePath(QStringLiteral("task_0.jsonl"))));
    QVERIFY(Pi0JsonlDataset::canOpen(dir.filePath(QStringLiteral("other.jsonl"))));
    QVERIFY(!Pi0JsonlDataset::canOpen(dir.filePath(QStringLiteral("rollouts.hdf5"))));
}

void Pi0JsonlDatasetTest::naturalFileOrder()
{
    QTemporaryDir dir;
    for (int task : {10, 2, 1})
        writeFile(dir.filePath(QStringLiteral("task_%1.jsonl").arg(task)), goodLine(0, task) + '\n');
    const Pi0JsonlDataset ds(dir.path());
    QCOMPARE(ds.size(), 3);
    QCOMPARE(ds.trajectory(0).key, QStringLiteral("task1_ep0"));
    QCOMPARE(ds.trajectory(1).key, QStringLiteral("task2_ep0"));
    QCOMPARE(ds.trajectory(2).key, QStringLiteral("task10_ep0"));
}

void Pi0JsonlDatasetTest::blankLinesAndCrlf()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("task_0.jsonl"));
    writeFile(file, goodLine(0) + "\r\n\r\n" + goodLine(1, 0, 6) + "\r\n\n");
    const Pi0JsonlDataset ds(file);
    QCOMPARE(ds.size(), 2);
    QCOMPARE(ds.trajectory(1).numTimestamps, 6);
    QCOMPARE(ds.loadTrajectory(0).features.rows(), 4);
    const TrajectoryData d = ds.loadTrajectory(1);
    QCOMPARE(d.features(5, 10), 5.0f + 11 / 16.0f);
}

void Pi0JsonlDatasetTest::noFramesAndBadIndex()
{
    QTemporaryDir dir;
    writeFile(dir.filePath(QStringLiteral("task_0.jsonl")), goodLine(0));
    const Pi0JsonlDataset ds(dir.path());
    QVERIFY_THROWS_EXCEPTION(DataError, ds.frame(0, 0));
    QVERIFY_THROWS_EXCEPTION(DataError, ds.loadTrajectory(1));
    QVERIFY_THROWS_EXCEPTION(DataError, ds.loadTrajectory(-1));
}

// One bad line among good ones: the bad trajectory reports file, trajectory and field, and the
// others stay usable. mode: "replace" `from` by `to`, "whole" line becomes `to`, "cut" the line
// right after `from`.
void Pi0JsonlDatasetTest::badLine_data()
{
    QTest::addColumn<QString>("mode");
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<bool>("last");       // the bad line is the last of the file (line 3)
    QTest::addColumn<bool>("atOpen");     // found while opening (in problems) or when loading
    QTest::addColumn<QString>("trajectory");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("message"); // a part of the message
    const QString r = QStringLiteral("replace");
    const QString ep1 = QStringLiteral("task0_ep1");
    const QString line2 = QStringLiteral("line 2");

    QTest::newRow("header: success is a string") << r << QByteArray("\"success\": true") << QByteArray("\"success\": \"true\"")
        << false << true << ep1 << QStringLiteral("success") << QStringLiteral("a string");
    QTest::newRow("header: success missing") << r << QByteArray("\"success\": true, ") << QByteArray()
        << false << true << ep1 << QStringLiteral("success") << QStringLiteral("missing");
    QTest::newRow("header: task_id missing") << r << QByteArray("\"task_id\": 0, ") << QByteArray()
        << false << true << line2 << QStringLiteral("task_id") << QStringLiteral("missing");
    QTest::newRow("header: episode_id fractional") << r << QByteArray("\"episode_id\": 1,") << QByteArray("\"episode_id\": 1.5,")
        << false << true << line2 << QStringLiteral("episode_id") << QStringLiteral("integer");
    QTest::newRow("header: task_description a number") << r << QByteArray("\"do it\"") << QByteArray("7")
        << false << true << ep1 << QStringLiteral("task_description") << QStringLiteral("is 7, expected a string");
    QTest::newRow("header: length a string") << r << QByteArray("\"length\": 4") << QByteArray("\"length\": \"4\"")
        << false << true << ep1 << QStringLiteral("length") << QStringLiteral("a string");
    QTest::newRow("header: length zero") << r << QByteArray("\"length\": 4") << QByteArray("\"length\": 0")
        << false << true << ep1 << QStringLiteral("length") << QStringLiteral("is 0, expected an integer >= 1");
    QTest::newRow("header: duplicate key") << r << QByteArray("\"episode_id\": 1,") << QByteArray("\"episode_id\": 0,")
        << false << true << line2 << QStringLiteral("episode_id") << QStringLiteral("duplicate");
    QTest::newRow("malformed JSON in header") << r << QByteArray("\"success\": true") << QByteArray("\"success\": tru")
        << false << true << line2 << QStringLiteral("success") << QStringLiteral("malformed JSON");
    QTest::newRow("not JSON at all") << QStringLiteral("whole") << QByteArray() << QByteArray("this is not json")
        << false << true << line2 << QString() << QStringLiteral("malformed JSON");
    QTest::newRow("not a JSON object") << QStringLiteral("whole") << QByteArray() << QByteArray("[1, 2, 3]")
        << false << true << line2 << QString() << QStringLiteral("not a JSON object");
    QTest::newRow("truncated last line in steps") << QStringLiteral("cut") << QByteArray("\"chunk_mse\": 2.1") << QByteArray()
        << true << true << ep1 << QStringLiteral("steps[2].chunk_mse") << QStringLiteral("ends early");
    QTest::newRow("truncated last line in header") << QStringLiteral("cut") << QByteArray("\"task_description\": \"do")
        << QByteArray() << true << true << QStringLiteral("line 3") << QStringLiteral("task_description")
        << QStringLiteral("ends early");
    QTest::newRow("step: statistic missing") << r << QByteArray("\"eef_z\": 2.375, ") << QByteArray()
        << false << false << ep1 << QStringLiteral("steps[2].eef_z") << QStringLiteral("missing");
    QTest::newRow("step: statistic a string") << r << QByteArray("\"chunk_mse\": 2.125") << QByteArray("\"chunk_mse\": \"2.125\"")
        << false << false << ep1 << QStringLiteral("steps[2].chunk_mse") << QStringLiteral("a string");
    QTest::newRow("step: statistic null") << r << QByteArray("\"chunk_mse\": 2.125") << QByteArray("\"chunk_mse\": null")
        << false << false << ep1 << QStringLiteral("steps[2].chunk_mse") << QStringLiteral("null");
    QTest::newRow("step: NaN") << r << QByteArray("\"chunk_mse\": 2.125") << QByteArray("\"chunk_mse\": NaN")
        << false << false << ep1 << QStringLiteral("steps[2].chunk_mse") << QStringLiteral("non-finite");
    QTest::newRow("step: -Infinity") << r << QByteArray("\"eef_z\": 3.375") << QByteArray("\"eef_z\": -Infinity")
        << false << false << ep1 << QStringLiteral("steps[3].eef_z") << QStringLiteral("non-finite");
    QTest::newRow("step: beyond float range") << r << QByteArray("\"chunk_mse\": 2.125") << QByteArray("\"chunk_mse\": 1e300")
        << false << false << ep1 << QStringLiteral("steps[2].chunk_mse") << QStringLiteral("float range");
    QTest::newRow("step: malformed JSON") << r << QByteArray("\"action_jerk\": 2.1875,") << QByteArray("\"action_jerk\": 2.1875,,")
        << false << false << ep1 << QStringLiteral("steps[2].action_jerk") << QStringLiteral("malformed JSON");
    QTest::newRow("steps count differs from length") << r << QByteArray("\"length\": 4") << QByteArray("\"length\": 5")
        << false << false << ep1 << QStringLiteral("steps") << QStringLiteral("4 steps but length is 5");
    QTest::newRow("step: t is not the index") << r << QByteArray("{\"t\": 2,") << QByteArray("{\"t\": 3,")
        << false << false << ep1 << QStringLiteral("steps[2].t") << QStringLiteral("expected 2");
    QTest::newRow("step: t missing") << r << QByteArray("{\"t\": 2, ") << QByteArray("{")
        << false << false << ep1 << QStringLiteral("steps[2].t") << QStringLiteral("missing");
    QTest::newRow("step: not an object") << r << stepText(3) << QByteArray("7")
        << false << false << ep1 << QStringLiteral("steps[3]") << QStringLiteral("expected an object");
    QTest::newRow("steps not an array") << r << stepsText(4) << QByteArray("\"steps\": {}")
        << false << false << ep1 << QStringLiteral("steps") << QStringLiteral("an object");
    QTest::newRow("steps missing") << r << ", " + stepsText(4) << QByteArray()
        << false << false << ep1 << QStringLiteral("steps") << QStringLiteral("missing");
}

void Pi0JsonlDatasetTest::badLine()
{
    QFETCH(QString, mode);
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(bool, last);
    QFETCH(bool, atOpen);
    QFETCH(QString, trajectory);
    QFETCH(QString, field);
    QFETCH(QString, message);

    QByteArray bad = goodLine(1);
    const qsizetype at = bad.indexOf(from);
    QVERIFY2(mode == QStringLiteral("whole") || at >= 0, from.constData());
    if (mode == QStringLiteral("replace"))
        bad.replace(at, from.size(), to);
    else if (mode == QStringLiteral("cut"))
        bad.truncate(at + from.size());
    else
        bad = to;
    // The real files end with a newline; a truncated last line does not.
    const QByteArray content = last ? goodLine(0) + '\n' + goodLine(2) + '\n' + bad
                                    : goodLine(0) + '\n' + bad + '\n' + goodLine(2) + '\n';
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("task_0.jsonl"));
    writeFile(file, content);

    const Pi0JsonlDataset ds(dir.path());
    QCOMPARE(ds.size(), 3);
    const int badIndex = last ? 2 : 1;
    const TrajectoryInfo &t = ds.trajectory(badIndex);
    QCOMPARE(t.problems.isEmpty(), !atOpen);
    if (trajectory.startsWith(QStringLiteral("line ")))
        QCOMPARE(t.key, QStringLiteral("task_0.jsonl:") + trajectory.mid(5));
    else
        QCOMPARE(t.key, trajectory);

    QString text;
    try {
        ds.loadTrajectory(badIndex);
        QFAIL("loading the bad trajectory did not throw");
    } catch (const DataError &e) {
        text = e.text();
        QCOMPARE(QFileInfo(e.file()).fileName(), QStringLiteral("task_0.jsonl"));
        QCOMPARE(e.trajectory(), trajectory);
        QCOMPARE(e.field(), field);
    }
    if (atOpen)
        QCOMPARE(t.problems.first(), text);
    QVERIFY2(text.contains(QStringLiteral("task_0.jsonl")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("trajectory '%1'").arg(trajectory)), qPrintable(text));
    if (!field.isEmpty())
        QVERIFY2(text.contains(QStringLiteral("field '%1'").arg(field)), qPrintable(text));
    QVERIFY2(text.contains(message), qPrintable(text));

    // The neighbours are untouched.
    for (int i = 0; i < 3; ++i) {
        if (i == badIndex)
            continue;
        QVERIFY(ds.trajectory(i).problems.isEmpty());
        QCOMPARE(ds.loadTrajectory(i).features.rows(), 4);
    }
}

// Nothing usable: the constructor throws, naming the file or folder.
void Pi0JsonlDatasetTest::badDataset_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("name");    // what the text must name
    QTest::addColumn<QString>("message");
    QTest::newRow("missing folder") << QStringLiteral("missing folder") << QStringLiteral("no_such_folder")
                                    << QStringLiteral("no such file");
    QTest::newRow("missing file") << QStringLiteral("missing file") << QStringLiteral("missing.jsonl")
                                  << QStringLiteral("no such file");
    QTest::newRow("empty folder") << QStringLiteral("empty folder") << QStringLiteral("emptyfolder")
                                  << QStringLiteral("no task_*.jsonl");
    QTest::newRow("blank lines only") << QStringLiteral("blank lines") << QStringLiteral("blankfolder")
                                      << QStringLiteral("no lines");
    QTest::newRow("empty single file") << QStringLiteral("empty file") << QStringLiteral("empty.jsonl")
                                       << QStringLiteral("no lines");
    QTest::newRow("dangling symlink") << QStringLiteral("dangling") << QStringLiteral("task_1.jsonl")
                                      << QStringLiteral("cannot read");
    QTest::newRow("unreadable file") << QStringLiteral("unreadable") << QStringLiteral("task_1.jsonl")
                                     << QStringLiteral("cannot read");
}

void Pi0JsonlDatasetTest::badDataset()
{
    QFETCH(QString, kind);
    QFETCH(QString, name);
    QFETCH(QString, message);
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    QString path = tmp.filePath(name);
    if (kind == QStringLiteral("empty folder")) {
        QVERIFY(QDir(tmp.path()).mkdir(name));
        writeFile(tmp.filePath(name + QStringLiteral("/notes.txt")), "not a rollout\n");
    } else if (kind == QStringLiteral("blank lines")) {
        QVERIFY(QDir(tmp.path()).mkdir(name));
        writeFile(tmp.filePath(name + QStringLiteral("/task_0.jsonl")), "\n  \n\n");
    } else if (kind == QStringLiteral("empty file")) {
        writeFile(path, QByteArray());
    } else if (kind == QStringLiteral("dangling") || kind == QStringLiteral("unreadable")) {
        writeFile(tmp.filePath(QStringLiteral("task_0.jsonl")), goodLine(0) + '\n');
        if (kind == QStringLiteral("dangling")) {
            QVERIFY(QFile::link(tmp.filePath(QStringLiteral("gone.jsonl")), path));
        } else {
            writeFile(path, goodLine(0, 1) + '\n');
            QVERIFY(QFile::setPermissions(path, QFileDevice::Permissions()));
            QFile probe(path);
            if (probe.open(QIODevice::ReadOnly))
                QSKIP("running with privileges that read any file (root); cannot make one unreadable");
        }
        path = tmp.path();
    }

    try {
        Pi0JsonlDataset ds(path);
        QFAIL("the constructor did not throw");
    } catch (const DataError &e) {
        QVERIFY2(e.text().contains(name), qPrintable(e.text()));
        QVERIFY2(e.text().contains(message), qPrintable(e.text()));
        QVERIFY(e.trajectory().isEmpty());
    }
}

QTEST_GUILESS_MAIN(Pi0JsonlDatasetTest)
#include "tst_pi0jsonldataset.moc"
