#include "testfiles.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "clirunner.h"

#include <QTemporaryDir>
#include <QTest>

// `failurespot-cli inspect` and `convert` as a user runs them.
class TestCliData : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_sample;

    using Result = CliResult;
    Result run(const QStringList &arguments) { return runCli(arguments); }

private Q_SLOTS:
    void initTestCase()
    {
        m_sample = testfiles::writeSample(m_dir.filePath(QStringLiteral("sample.h5")), testfiles::makeSample());
    }

    void inspectJson()
    {
        const Result r = run({QStringLiteral("inspect"), m_sample, QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o[QStringLiteral("policy")].toString(), QStringLiteral("pi0"));
        QCOMPARE(o[QStringLiteral("H")].toInt(), 4);
        QCOMPARE(o[QStringLiteral("K")].toInt(), 2);
        QCOMPARE(o[QStringLiteral("D")].toInt(), 7);
        QCOMPARE(o[QStringLiteral("F")].toInt(), 8);
        QCOMPARE(o[QStringLiteral("trajectory_count")].toInt(), 3);
        QCOMPARE(o[QStringLiteral("success_rate")].toDouble(), 2.0 / 3.0);
        QCOMPARE(o[QStringLiteral("timestamps")].toObject()[QStringLiteral("max")].toInt(), 7);
        const QJsonArray trajectories = o[QStringLiteral("trajectories")].toArray();
        QCOMPARE(trajectories.size(), 3);
        QCOMPARE(trajectories[0].toObject()[QStringLiteral("key")].toString(), QStringLiteral("demo1"));
        QVERIFY(trajectories[0].toObject()[QStringLiteral("frames")].toBool());
        QCOMPARE(o[QStringLiteral("tasks")].toArray().size(), 3);
    }

    void inspectText()
    {
        const Result r = run({QStringLiteral("inspect"), m_sample});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("H, K, D, F  4, 2, 7, 8"));
        QVERIFY(r.out.contains("success rate 66.7 %"));
    }

    void inspectBadFileFailsClearly()
    {
        const QString bad = m_dir.filePath(QStringLiteral("bad.h5"));
        testfiles::writeBytes(bad, "nope");
        const Result r = run({QStringLiteral("inspect"), bad});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains(bad.toUtf8()));
        QVERIFY(r.err.contains("not an HDF5 file"));
    }

    void simulateCamerasAndInspect_data()
    {
        QTest::addColumn<QString>("cameras"); // --cameras; empty: the option left out
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("default: the agent view") << QString() << QStringList{QStringLiteral("agentview")};
        QTest::newRow("agent view and wrist") << QStringLiteral("agentview,wrist")
                                              << QStringList{QStringLiteral("agentview"), QStringLiteral("wrist")};
        // The agent view is the default camera whatever the order asked for.
        QTest::newRow("wrist first") << QStringLiteral("wrist,agentview")
                                     << QStringList{QStringLiteral("agentview"), QStringLiteral("wrist")};
        QTest::newRow("wrist only") << QStringLiteral("wrist") << QStringList{QStringLiteral("wrist")};
    }

    void simulateCamerasAndInspect()
    {
        QFETCH(QString, cameras);
        QFETCH(QStringList, expected);
        const QString path = m_dir.filePath(QStringLiteral("cameras-%1.h5").arg(QString::fromLatin1(QTest::currentDataTag())).replace(u' ', u'-'));
        QStringList args{QStringLiteral("simulate"), QStringLiteral("--policy"), QStringLiteral("pi0"), QStringLiteral("--tasks"),
                         QStringLiteral("1"), QStringLiteral("--rollouts"), QStringLiteral("2"), QStringLiteral("--feature-dim"),
                         QStringLiteral("8"), QStringLiteral("--frame-size"), QStringLiteral("16"), QStringLiteral("-o"), path};
        if (!cameras.isEmpty())
            args << QStringLiteral("--cameras") << cameras;
        const Result s = run(args);
        QVERIFY2(s.code == 0, s.err.constData());
        const Result j = run({QStringLiteral("inspect"), path, QStringLiteral("--json")});
        QCOMPARE(j.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(j.out).object();
        QCOMPARE(o[QStringLiteral("cameras")].toVariant().toStringList(), expected);
        const QJsonArray perTrajectory = o[QStringLiteral("trajectories")].toArray()[0].toObject()[QStringLiteral("cameras")].toArray();
        QCOMPARE(perTrajectory.size(), expected.size());
        for (int c = 0; c < expected.size(); ++c) {
            const QJsonObject camera = perTrajectory[c].toObject();
            QCOMPARE(camera[QStringLiteral("name")].toString(), expected[c]);
            QCOMPARE(camera[QStringLiteral("location")].toString(), QStringLiteral("obs/%1_rgb").arg(expected[c]));
            QCOMPARE(camera[QStringLiteral("width")].toInt(), 16);
        }
        const Result t = run({QStringLiteral("inspect"), path});
        QVERIFY2(t.out.contains("cameras     " + expected.join(QStringLiteral(", ")).toUtf8()), t.out.constData());
        // Conversion keeps every camera.
        const QString copy = path + QStringLiteral(".copy.h5");
        QCOMPARE(run({QStringLiteral("convert"), path, QStringLiteral("-o"), copy}).code, 0);
        QJsonObject converted = QJsonDocument::fromJson(run({QStringLiteral("inspect"), copy, QStringLiteral("--json")}).out).object();
        QJsonObject original = o;
        converted.remove(QStringLiteral("file"));
        original.remove(QStringLiteral("file"));
        QCOMPARE(converted, original);
    }

    void simulateRefusesAnUnknownCamera()
    {
        const Result r = run({QStringLiteral("simulate"), QStringLiteral("--policy"), QStringLiteral("pi0"), QStringLiteral("--cameras"),
                              QStringLiteral("agentview,top"), QStringLiteral("-o"), m_dir.filePath(QStringLiteral("never.h5"))});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains("unknown camera 'top'"), r.err.constData());
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("never.h5"))));
    }

    void convertRoundTrip()
    {
        const QString copy = m_dir.filePath(QStringLiteral("copy.h5"));
        const Result r = run({QStringLiteral("convert"), m_sample, QStringLiteral("-o"), copy});
        QCOMPARE(r.code, 0);
        QVERIFY(r.err.contains("converting 3/3"));
        const Result a = run({QStringLiteral("inspect"), m_sample, QStringLiteral("--json")});
        const Result b = run({QStringLiteral("inspect"), copy, QStringLiteral("--json")});
        QJsonObject oa = QJsonDocument::fromJson(a.out).object(), ob = QJsonDocument::fromJson(b.out).object();
        oa.remove(QStringLiteral("file"));
        ob.remove(QStringLiteral("file"));
        QCOMPARE(ob, oa);
    }

    void unknownCommandIsAUsageError()
    {
        QCOMPARE(run({QStringLiteral("frobnicate")}).code, 2);
    }

    // Every command line of --help reads "  NAME  summary": at least two spaces between a
    // name and its summary, however long the name ("contact-sheet" once ran into its text).
    void helpKeepsNamesAndSummariesApart()
    {
        const CliResult r = run({QStringLiteral("--help")});
        const QStringList lines = QString::fromUtf8(r.err).split(u'\n');
        const qsizetype start = lines.indexOf(QStringLiteral("commands:"));
        QVERIFY(start >= 0);
        int commands = 0;
        for (qsizetype i = start + 1; i < lines.size() && !lines[i].isEmpty(); ++i, ++commands) {
            const QString line = lines[i];
            QVERIFY2(line.startsWith(QStringLiteral("  ")), qPrintable(line));
            const qsizetype nameEnd = line.indexOf(u' ', 2);
            QVERIFY2(nameEnd > 2 && line.mid(nameEnd, 2) == QStringLiteral("  "), qPrintable(line));
        }
        QVERIFY(commands >= 10);
        QVERIFY(r.err.contains("contact-sheet  "));
    }
};

QTEST_GUILESS_MAIN(TestCliData)
#include "tst_clidata.moc"
