#include "clirunner.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

// Every data command a user runs on real statistics-only rollouts, one file per task (the
// pi0.5 RoboCasa files: hidden states and ten named signals; no actions, chunks, frames or
// timestamp labels), on one file and on their folder opened as one dataset.
class TestCliMultiFile : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    const QString m_folder = QStringLiteral(FS_SHARED_DATA_DIR "/pi05-robocasa");
    const QString m_file = m_folder + QStringLiteral("/TurnOnStove.h5");

    // One thread for the matrix products: these are small, and on a machine busy with other
    // work OpenMP's waiting threads make them many times slower.
    CliResult run(const QStringList &arguments) const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("OMP_NUM_THREADS"), QStringLiteral("1"));
        return runCli(arguments, 120000, env);
    }

    QString out(const QString &name) const { return m_dir.filePath(name); }

    // Kept per path: opening the folder is the slow part of inspect.
    QJsonObject inspectJson(const QString &path)
    {
        if (!m_inspected.contains(path))
            m_inspected.insert(path, QJsonDocument::fromJson(run({QStringLiteral("inspect"), path, QStringLiteral("--json")}).out).object());
        return m_inspected.value(path);
    }
    QHash<QString, QJsonObject> m_inspected;

    // Rows of a per-timestep CSV: one per timestamp of every trajectory.
    static int totalTimestamps(const QJsonObject &inspect)
    {
        int rows = 0;
        for (const QJsonValue &t : inspect.value(QStringLiteral("trajectories")).toArray())
            rows += t.toObject().value(QStringLiteral("T")).toInt();
        return rows;
    }

    static QList<QByteArray> lines(const QString &csv)
    {
        QFile f(csv);
        return f.open(QIODevice::ReadOnly) ? f.readAll().trimmed().split('\n') : QList<QByteArray>();
    }

    void addPaths()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<int>("trajectories");
        QTest::addColumn<QString>("firstKey");
        QTest::newRow("one file") << m_file << 50 << QStringLiteral("demo_0");
        QTest::newRow("the folder") << m_folder << 597 << QStringLiteral("CloseDrawer/demo_0");
    }

private Q_SLOTS:
    void initTestCase()
    {
        if (!QFileInfo::exists(m_file))
            QSKIP(qPrintable(QStringLiteral("%1 is absent: the real pi0.5 RoboCasa files are not tested").arg(m_file)));
    }

    void inspect_data() { addPaths(); }
    void inspect()
    {
        QFETCH(QString, path);
        QFETCH(int, trajectories);
        QFETCH(QString, firstKey);
        const CliResult text = run({QStringLiteral("inspect"), path});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("H, K, D, F  50, 5, 0, 1024"));
        QVERIFY(text.out.contains(QStringLiteral("trajectories %1,").arg(trajectories).toUtf8()));
        // A property of the whole file, said once, not on every trajectory.
        QCOMPARE(text.out.count("zero width"), qsizetype(1));
        const QJsonObject o = inspectJson(path);
        QCOMPARE(o.value(QStringLiteral("trajectory_count")).toInt(), trajectories);
        QCOMPARE(o.value(QStringLiteral("signals")).toArray().size(), 10);
        const QJsonArray list = o.value(QStringLiteral("trajectories")).toArray();
        QCOMPARE(list.first().toObject().value(QStringLiteral("key")).toString(), firstKey);
        for (const QJsonValue &t : list)
            QVERIFY(!t.toObject().contains(QStringLiteral("notes")));
    }

    void signalsScoreTrain_data() { addPaths(); }
    void signalsScoreTrain()
    {
        QFETCH(QString, path);
        QFETCH(QString, firstKey);
        const QString tag = QString::fromUtf8(QTest::currentDataTag()).replace(u' ', u'-');
        const int rows = totalTimestamps(inspectJson(path));
        const QString signalsCsv = out(tag + QStringLiteral("-signals.csv"));
        const CliResult s = run({QStringLiteral("signals"), path, QStringLiteral("-o"), signalsCsv});
        QVERIFY2(s.code == 0, s.err.constData());
        QList<QByteArray> csv = lines(signalsCsv);
        QCOMPARE(csv.size(), rows + 1);
        QVERIFY(csv[1].startsWith((firstKey + u',').toUtf8()));

        const QString model = out(tag + QStringLiteral(".fsdet"));
        const CliResult t = run({QStringLiteral("train"), path, QStringLiteral("--epochs"), QStringLiteral("1"), QStringLiteral("--hidden"),
                                 QStringLiteral("16"), QStringLiteral("--labels"), QStringLiteral("trajectory"), QStringLiteral("-o"), model});
        QVERIFY2(t.code == 0, t.err.constData());
        QVERIFY(t.out.contains("MLP(F=1024"));
        const QString scores = out(tag + QStringLiteral("-scores.csv"));
        const CliResult sc = run({QStringLiteral("score"), model, path, QStringLiteral("-o"), scores});
        QVERIFY2(sc.code == 0, sc.err.constData());
        csv = lines(scores);
        QCOMPARE(csv.size(), rows + 1);
        QVERIFY2(csv[0].startsWith("trajectory,t,"), csv[0].constData());
        QVERIFY(csv[1].startsWith((firstKey + QStringLiteral(",0,")).toUtf8()));
    }

    void convertKeepsEverything()
    {
        const QString copy = out(QStringLiteral("TurnOnStove-copy.h5"));
        const CliResult c = run({QStringLiteral("convert"), m_file, QStringLiteral("-o"), copy});
        QVERIFY2(c.code == 0, c.err.constData());
        QJsonObject original = inspectJson(m_file), converted = inspectJson(copy);
        original.remove(QStringLiteral("file"));
        converted.remove(QStringLiteral("file"));
        QCOMPARE(converted, original);
        // The arrays too: the weak-supervision signals of the copy are those of the original.
        QVERIFY(run({QStringLiteral("signals"), m_file, QStringLiteral("-o"), out(QStringLiteral("a.csv"))}).code == 0);
        QVERIFY(run({QStringLiteral("signals"), copy, QStringLiteral("-o"), out(QStringLiteral("b.csv"))}).code == 0);
        QCOMPARE(lines(out(QStringLiteral("b.csv"))), lines(out(QStringLiteral("a.csv"))));
    }

    void convertFolderIntoOneFile()
    {
        // The first 60 span two files; their keys lose the '/' HDF5 would read as a subgroup.
        const QString one = out(QStringLiteral("first60.h5"));
        const CliResult c = run({QStringLiteral("convert"), m_folder, QStringLiteral("--limit"), QStringLiteral("60"), QStringLiteral("-o"), one});
        QVERIFY2(c.code == 0, c.err.constData());
        const QJsonObject o = inspectJson(one);
        QCOMPARE(o.value(QStringLiteral("trajectory_count")).toInt(), 60);
        QStringList keys;
        for (const QJsonValue &t : o.value(QStringLiteral("trajectories")).toArray())
            keys << t.toObject().value(QStringLiteral("key")).toString();
        QVERIFY2(keys.contains(QStringLiteral("CloseDrawer_demo_0")), qPrintable(keys.join(u' ')));
        QVERIFY2(keys.contains(QStringLiteral("CoffeePressButton_demo_0")), qPrintable(keys.join(u' ')));
        QCOMPARE(o.value(QStringLiteral("tasks")).toArray().size(), 2);
    }

    void experimentOnOneTaskSplitsRollouts()
    {
        // One task: the protocol splits its rollouts, and every unseen number is not applicable.
        const QString dir = out(QStringLiteral("one"));
        const CliResult r = run({QStringLiteral("experiment"), QStringLiteral("--data"), m_file, QStringLiteral("--methods"),
                                 QStringLiteral("SAFE-MLP"), QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--epochs"),
                                 QStringLiteral("0.03"), QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--no-figures"),
                                 QStringLiteral("-o"), dir});
        QVERIFY2(r.code == 0, r.err.constData());
        QFile f(QDir(dir).filePath(QStringLiteral("tables.md")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray tables = f.readAll();
        QVERIFY2(tables.contains("n/a (one task)"), tables.constData());
    }

    void experimentOnTheFolderBothFeatures()
    {
        const QString dir = out(QStringLiteral("experiment"));
        const CliResult r = run({QStringLiteral("experiment"), QStringLiteral("--data"), m_folder, QStringLiteral("--features"), QStringLiteral("both"),
                                 QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--epochs"), QStringLiteral("0.03"),
                                 QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--no-figures"), QStringLiteral("-o"), dir});
        QVERIFY2(r.code == 0, r.err.constData());
        QFile f(QDir(dir).filePath(QStringLiteral("results.json")));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject results = QJsonDocument::fromJson(f.readAll()).object();
        // The folder's name, then the same data with the signals as features.
        QCOMPARE(results.value(QStringLiteral("dataset_order")).toArray(),
                 (QJsonArray{QStringLiteral("pi05-robocasa"), QStringLiteral("pi05-robocasa (signals)")}));
        for (const QString &name : {QStringLiteral("pi05-robocasa"), QStringLiteral("pi05-robocasa (signals)")}) {
            const QJsonObject safe = results.value(QStringLiteral("datasets")).toObject().value(name).toObject().value(QStringLiteral("SAFE-MLP")).toObject();
            QVERIFY2(safe.value(QStringLiteral("applicable")).toBool(), qPrintable(name));
            const double auroc = safe.value(QStringLiteral("metrics")).toObject().value(QStringLiteral("unseen.trajectory_auroc")).toObject()
                                     .value(QStringLiteral("mean")).toDouble(-1);
            QVERIFY2(auroc >= 0.0 && auroc <= 1.0, qPrintable(name));
        }
        QFile tables(QDir(dir).filePath(QStringLiteral("tables.md")));
        QVERIFY(tables.open(QIODevice::ReadOnly));
        QVERIFY(tables.readAll().contains("| pi05-robocasa seen traj | pi05-robocasa unseen traj |"));
    }
};

QTEST_GUILESS_MAIN(TestCliMultiFile)
#include "tst_climultifile.moc"
