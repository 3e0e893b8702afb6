#include "clirunner.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

// The data commands on the real LeRobot v2.1 dataset (../shared/data/lerobot-g1), opened as it
// is: 100 episodes of a Unitree G1, 26 state and 26 action floats per frame, 8 AV1 videos.
class TestCliLerobot : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    const QString m_folder = QStringLiteral(FS_SHARED_DATA_DIR "/lerobot-g1");
    static constexpr int kFrames = 35965; // info.json's total_frames

    CliResult run(const QStringList &arguments) const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OMP_NUM_THREADS"), QStringLiteral("1"));
        return runCli(arguments, 120000, env);
    }
    QJsonObject inspect(const QStringList &extra) const
    {
        const CliResult r = run(QStringList{QStringLiteral("inspect"), m_folder, QStringLiteral("--json")} + extra);
        return QJsonDocument::fromJson(r.out).object();
    }
    static int lineCount(const QString &path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? int(f.readAll().trimmed().split('\n').size()) : -1;
    }

private Q_SLOTS:
    void initTestCase()
    {
        if (!QFileInfo::exists(m_folder + QStringLiteral("/meta/info.json")))
            QSKIP("../shared/data/lerobot-g1 is absent: the LeRobot CLI path is not tested");
    }

    void inspectsTheFolder()
    {
        const CliResult text = run({QStringLiteral("inspect"), m_folder});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("format      lerobot v2"));
        QVERIFY(text.out.contains("92 of 100 episodes lack some video files"));
        const QJsonObject all = inspect({});
        QCOMPARE(all.value(QStringLiteral("trajectories")).toArray().size(), 100);
        QCOMPARE(all.value(QStringLiteral("F")).toInt(), 52); // 26 state + 26 action
        QCOMPARE(all.value(QStringLiteral("format")).toString(), QStringLiteral("lerobot"));
        const CliResult action = run({QStringLiteral("inspect"), m_folder, QStringLiteral("--features"), QStringLiteral("action")});
        QVERIFY2(action.out.contains("H, K, D, F  1, 1, 26, 26"), action.out.constData());
        const CliResult bad = run({QStringLiteral("inspect"), m_folder, QStringLiteral("--features"), QStringLiteral("nope")});
        QCOMPARE(bad.code, 1);
        QVERIFY2(bad.err.contains("meta/info.json: field 'features.nope'"), bad.err.constData());
    }

    void convertsReferencingTheVideos()
    {
        const QString out = m_dir.filePath(QStringLiteral("g1.h5"));
        const CliResult r = run({QStringLiteral("convert"), m_folder, QStringLiteral("-o"), out});
        QCOMPARE(r.code, 0);
        QVERIFY(QFileInfo(out).size() < 64 << 20); // frames stay in the mp4s
        const CliResult copy = run({QStringLiteral("inspect"), out});
        QVERIFY2(copy.out.contains("video 8"), copy.out.constData());
        QVERIFY(copy.out.contains("H, K, D, F  1, 1, 26, 52"));
    }

    // Labels made on the dataset go back to LeRobot users keyed by episode_index, t_dev and t_rec
    // as frame_index and as timestamp seconds (30 fps).
    void exportsLabelsForLerobot()
    {
        const QString labels = m_dir.filePath(QStringLiteral("labels.json"));
        QFile file(labels);
        QVERIFY(file.open(QIODevice::WriteOnly));
        const QJsonArray rows{
            QJsonObject{{QStringLiteral("trajectory"), QStringLiteral("episode_4")}, {QStringLiteral("outcome"), QStringLiteral("recovered")},
                        {QStringLiteral("t_dev"), 60}, {QStringLiteral("t_rec"), 90}, {QStringLiteral("annotator"), QStringLiteral("ana")},
                        {QStringLiteral("failure_mode"), QStringLiteral("drop")}},
            QJsonObject{{QStringLiteral("trajectory"), QStringLiteral("episode_7")}, {QStringLiteral("outcome"), QStringLiteral("clean success")},
                        {QStringLiteral("annotator"), QStringLiteral("ana")}}};
        file.write(QJsonDocument(QJsonObject{{QStringLiteral("format"), QStringLiteral("failurespot-labels")}, {QStringLiteral("version"), 1},
                                             {QStringLiteral("annotations"), rows}}).toJson());
        file.close();
        const QString db = m_dir.filePath(QStringLiteral("g1.sqlite"));
        const CliResult import = run({QStringLiteral("labels"), QStringLiteral("import"), db, labels, QStringLiteral("--dataset"), m_folder});
        QVERIFY2(import.code == 0, import.err.constData());
        const QString out = m_dir.filePath(QStringLiteral("labels.jsonl"));
        const CliResult exported = run({QStringLiteral("labels"), QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("lerobot"),
                                        QStringLiteral("--data"), m_folder, QStringLiteral("-o"), out});
        QVERIFY2(exported.code == 0, exported.err.constData());
        QFile result(out);
        QVERIFY(result.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = result.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 2);
        const QJsonObject first = QJsonDocument::fromJson(lines[0]).object();
        QCOMPARE(first.value(QStringLiteral("episode_index")).toInt(), 4);
        QCOMPARE(first.value(QStringLiteral("outcome")).toString(), QStringLiteral("recovered"));
        QCOMPARE(first.value(QStringLiteral("t_dev_frame_index")).toInt(), 60);
        QCOMPARE(first.value(QStringLiteral("t_dev_timestamp")).toDouble(), 2.0);
        QCOMPARE(first.value(QStringLiteral("t_rec_timestamp")).toDouble(), 3.0);
        QCOMPARE(first.value(QStringLiteral("failure_mode")).toString(), QStringLiteral("drop"));
        const QJsonObject second = QJsonDocument::fromJson(lines[1]).object();
        QCOMPARE(second.value(QStringLiteral("episode_index")).toInt(), 7);
        QVERIFY(second.value(QStringLiteral("t_dev_frame_index")).isNull());
        const CliResult noData = run({QStringLiteral("labels"), QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("lerobot"),
                                      QStringLiteral("-o"), out});
        QVERIFY2(noData.code != 0 && noData.err.contains("--data"), noData.err.constData());
    }

    void signalsTrainAndScore()
    {
        const QString signals = m_dir.filePath(QStringLiteral("signals.csv"));
        QCOMPARE(run({QStringLiteral("signals"), m_folder, QStringLiteral("-o"), signals}).code, 0);
        QCOMPARE(lineCount(signals), kFrames + 1);
        const QString model = m_dir.filePath(QStringLiteral("g1.fsm"));
        const CliResult train = run({QStringLiteral("train"), m_folder, QStringLiteral("-o"), model, QStringLiteral("--epochs"),
                                     QStringLiteral("1"), QStringLiteral("--hidden"), QStringLiteral("16")});
        QVERIFY2(train.code == 0, train.err.constData());
        const QString scores = m_dir.filePath(QStringLiteral("scores.csv"));
        QCOMPARE(run({QStringLiteral("score"), model, m_folder, QStringLiteral("-o"), scores}).code, 0);
        QCOMPARE(lineCount(scores), kFrames + 1);
    }

    // The smallest experiment (one method, one seed, a twentieth of its epochs) on a LeRobot
    // column: lerobot-g1 has one task and no outcomes, so the cell is computed but its AUROCs
    // are undefined; its scores cover the held-out episodes frame by frame.
    void experimentOnAColumn()
    {
        const QString dir = m_dir.filePath(QStringLiteral("experiment"));
        const QStringList common{QStringLiteral("experiment"), QStringLiteral("--data"), m_folder, QStringLiteral("--seeds"), QStringLiteral("1"),
                                 QStringLiteral("--epochs"), QStringLiteral("0.05"), QStringLiteral("--methods"), QStringLiteral("SAFE-MLP"),
                                 QStringLiteral("--no-figures"), QStringLiteral("-o"), dir, QStringLiteral("--features")};
        const CliResult r = run(common + QStringList{QStringLiteral("observation.state")});
        QVERIFY2(r.code == 0, r.err.constData());
        QFile manifest(dir + QStringLiteral("/experiment.json"));
        QVERIFY(manifest.open(QIODevice::ReadOnly));
        const QJsonObject options = QJsonDocument::fromJson(manifest.readAll()).object().value(QStringLiteral("options")).toObject();
        QCOMPARE(options.value(QStringLiteral("feature_column")).toString(),
                 QStringLiteral("observation.state"));
        QFile results(dir + QStringLiteral("/results.json"));
        QVERIFY(results.open(QIODevice::ReadOnly));
        const QJsonObject cell = QJsonDocument::fromJson(results.readAll())
                                     .object()
                                     .value(QStringLiteral("datasets"))
                                     .toObject()
                                     .value(QStringLiteral("lerobot-g1"))
                                     .toObject()
                                     .value(QStringLiteral("SAFE-MLP"))
                                     .toObject();
        QVERIFY(cell.value(QStringLiteral("applicable")).toBool());
        QVERIFY(cell.value(QStringLiteral("single_task")).toBool());
        QFile scores(dir + QStringLiteral("/scores/lerobot-g1/safe-mlp/seed0.csv"));
        QVERIFY(scores.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = scores.readAll().trimmed().split('\n');
        QVERIFY(rows.size() > 1000 && rows.size() < kFrames); // the held-out share of the frames
        for (qsizetype i = 1; i < rows.size(); ++i) {
            const QList<QByteArray> cells = rows[i].split(',');
            QVERIFY2(cells.size() == 8 && cells[0].startsWith("episode_"), rows[i].constData());
            // score: SAFE's running sum of p, the per-frame failure probability.
            bool okScore = false, okP = false;
            const double score = cells[5].toDouble(&okScore), p = cells[6].toDouble(&okP);
            QVERIFY2(okScore && okP && p >= 0 && p <= 1 && score >= p && std::isfinite(score), rows[i].constData());
        }
        // A column changes every cell while the episodes stay the same: the folder refuses it.
        const CliResult other = run(common + QStringList{QStringLiteral("action")});
        QVERIFY2(other.code != 0 && other.err.contains("options.feature_column"), other.err.constData());
        const CliResult bad = run(common + QStringList{QStringLiteral("nope")});
        QVERIFY2(bad.code != 0 && bad.err.contains("meta/info.json: field 'features.nope'"), bad.err.constData());
    }

    // realism needs outcomes; lerobot-g1 records none, so it says which field is missing after
    // opening the dataset on the column asked for.
    void realismNamesTheMissingOutcome()
    {
        const CliResult r = run({QStringLiteral("realism"), m_folder, QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--features"),
                                 QStringLiteral("action")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("episode_0': field 'success': no outcome"), r.err.constData());
        const CliResult bad = run({QStringLiteral("realism"), m_folder, QStringLiteral("--features"), QStringLiteral("nope")});
        QVERIFY2(bad.code == 1 && bad.err.contains("meta/info.json: field 'features.nope'"), bad.err.constData());
    }

    void labelsImportTakesTheColumn()
    {
        const QString db = m_dir.filePath(QStringLiteral("truth.sqlite"));
        const CliResult bad = run({QStringLiteral("labels"), QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), m_folder,
                                   QStringLiteral("--features"), QStringLiteral("nope")});
        QVERIFY2(bad.code != 0 && bad.err.contains("meta/info.json: field 'features.nope'"), bad.err.constData());
        const CliResult ok = run({QStringLiteral("labels"), QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), m_folder,
                                  QStringLiteral("--features"), QStringLiteral("action")});
        QVERIFY2(ok.code == 0 || ok.err.contains("carry no ground truth"), ok.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliLerobot)
#include "tst_clilerobot.moc"
