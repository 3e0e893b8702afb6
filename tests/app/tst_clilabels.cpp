#include "testfiles.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "clirunner.h"

#include <QTemporaryDir>
#include <QTest>

// `failurespot-cli labels` as a user runs it: ground truth in, round trip, agreement, rejections.
class TestCliLabels : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_sample;

    using Result = CliResult;
    Result run(const QStringList &arguments) { return runCli(QStringList{QStringLiteral("labels")} + arguments); }
    QString path(const char *name) const { return m_dir.filePath(QLatin1String(name)); }
    static QByteArray readAll(const QString &file)
    {
        QFile f(file);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_sample = testfiles::writeSample(path("sample.h5"), testfiles::makeSample());
    }

    void groundTruthRoundTripAndAgreement()
    {
        const QString db = path("a.db");
        Result r = run({QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), m_sample});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.err.contains("3 added"));
        for (const char *format : {"csv", "json"}) {
            const QString first = m_dir.filePath(QStringLiteral("first.%1").arg(QLatin1String(format)));
            const QString second = m_dir.filePath(QStringLiteral("second.%1").arg(QLatin1String(format)));
            const QString copy = m_dir.filePath(QStringLiteral("copy-%1.db").arg(QLatin1String(format)));
            QCOMPARE(run({QStringLiteral("export"), db, QStringLiteral("--format"), QLatin1String(format), QStringLiteral("-o"), first}).code, 0);
            // Into a new database: without --dataset the fingerprint is unknown there.
            r = run({QStringLiteral("import"), copy, first});
            QCOMPARE(r.code, 1);
            QVERIFY(r.err.contains("row 1: trajectory 'demo1': field 'dataset'"));
            r = run({QStringLiteral("import"), copy, first, QStringLiteral("--dataset"), m_sample});
            QVERIFY2(r.code == 0, r.err.constData());
            QCOMPARE(run({QStringLiteral("export"), copy, QStringLiteral("--format"), QLatin1String(format), QStringLiteral("-o"), second}).code, 0);
            QCOMPARE(readAll(second), readAll(first));
        }

        // A second annotator whose onset for demo_2 is one timestamp later (3 instead of 2).
        QByteArray csv = readAll(path("first.csv"));
        csv.replace("failure,labeled,2,,simulated,", "failure,labeled,3,,bob,");
        csv.replace(",simulated,,,,0,0,simulated,", ",bob,,,,0,0,human,"); // note, failure_mode, its name: empty; no time
        const QString bob = path("bob.csv");
        testfiles::writeBytes(bob, csv);
        r = run({QStringLiteral("import"), db, bob});
        QVERIFY2(r.code == 0, r.err.constData());
        r = run({QStringLiteral("agreement"), db, QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        const QJsonObject report = QJsonDocument::fromJson(r.out).object();
        const QJsonObject overall = report[QStringLiteral("overall")].toObject();
        QCOMPARE(overall[QStringLiteral("trajectories")].toInt(), 3);
        QCOMPARE(overall[QStringLiteral("mean_t_dev_diff")].toDouble(), 1.0);
        // Items: 7 + 5 + 6 = 18; they differ only at t = 2 of demo_2.
        // p_o = 17/18; A (bob) 1s = 2, B (simulated) 1s = 3: p_e = (2*3 + 16*15) / 324.
        const double po = 17.0 / 18.0, pe = (2.0 * 3.0 + 16.0 * 15.0) / 324.0;
        QVERIFY(qAbs(overall[QStringLiteral("kappa")].toDouble() - (po - pe) / (1.0 - pe)) < 1e-9);
        QCOMPARE(run({QStringLiteral("agreement"), db}).code, 0);

        // Conflicts are reported per row, exit 1, and --force overwrites.
        csv.replace("failure,labeled,3,,bob,", "failure,labeled,4,,bob,");
        testfiles::writeBytes(bob, csv);
        r = run({QStringLiteral("import"), db, bob});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("trajectory 'demo_2': field 't_dev': conflicts"));
        QVERIFY(r.err.contains("nothing was imported"));
        r = run({QStringLiteral("import"), db, bob, QStringLiteral("--force")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.err.contains("1 replaced"));
    }

    // The taxonomy from the command line: list, add, rename, retire, and the one line per new
    // mode an import prints; --strict-modes and --mode-map; a refused import into a new path
    // leaves no database behind.
    void modesAndUnknownModes()
    {
        testfiles::Sample sample = testfiles::makeSample();
        sample.trajectories[1].gtMode = QStringLiteral("object slip");
        const QString foreign = testfiles::writeSample(path("foreign.h5"), sample);

        const QString fresh = path("never.db");
        Result r = run({QStringLiteral("import"), fresh, QStringLiteral("--from-ground-truth"), foreign, QStringLiteral("--strict-modes")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("field 'failure_mode': 'object slip' is not one of: repeated-grasp"), r.err.constData());
        QVERIFY(r.err.contains("nothing was imported"));
        QVERIFY(!QFileInfo::exists(fresh));
        QVERIFY(run({QStringLiteral("modes"), fresh}).code != 0); // listing does not create it either
        QVERIFY(!QFileInfo::exists(fresh));

        const QString map = path("map.csv");
        testfiles::writeBytes(map, "name,mode\nObject Slip,drop\n");
        const QString mapped = path("mapped.db");
        r = run({QStringLiteral("import"), mapped, QStringLiteral("--from-ground-truth"), foreign, QStringLiteral("--strict-modes"),
                 QStringLiteral("--mode-map"), map});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(!r.err.contains("new failure mode"));

        const QString db = path("modes.db");
        r = run({QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), foreign});
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.err.count("new failure mode"), 1);
        QVERIFY(r.err.contains("new failure mode 'object-slip' (\"object slip\")"));
        r = run({QStringLiteral("modes"), db, QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        const QJsonArray modes = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(modes.size(), 6);
        QCOMPARE(modes.last().toObject().value(QStringLiteral("id")).toString(), QStringLiteral("object-slip"));

        r = run({QStringLiteral("modes"), db, QStringLiteral("--add"), QStringLiteral("collision"), QStringLiteral("collision with the table"),
                 QStringLiteral("--description"), QStringLiteral("the arm hits the table")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(r.out.contains("collision with the table"));
        QVERIFY(r.out.contains("the arm hits the table"));
        r = run({QStringLiteral("modes"), db, QStringLiteral("--rename"), QStringLiteral("object-slip"), QStringLiteral("slip")});
        QVERIFY2(r.code == 0, r.err.constData());
        r = run({QStringLiteral("modes"), db, QStringLiteral("--retire"), QStringLiteral("object-slip")});
        QVERIFY2(r.code == 0, r.err.constData());
        bool retired = false;
        for (const QByteArray &line : r.out.split('\n'))
            retired = retired || (line.contains(" object-slip ") && line.contains(" slip ") && line.endsWith("retired"));
        QVERIFY2(retired, r.out.constData());
        r = run({QStringLiteral("modes"), db, QStringLiteral("--add"), QStringLiteral("big-swings"), QStringLiteral("Large amplitude motion")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("already failure mode 'swinging'"), r.err.constData());
        QCOMPARE(run({QStringLiteral("modes"), db, QStringLiteral("--retire"), QStringLiteral("a"), QStringLiteral("extra")}).code, 2);

        // Exports carry the id and the current name.
        QCOMPARE(run({QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("csv"), QStringLiteral("-o"), path("modes.csv")}).code, 0);
        QVERIFY(readAll(path("modes.csv")).contains(",object-slip,slip,"));
    }

    void overlapShowsAndSets()
    {
        const QString db = path("overlap.db");
        QVERIFY(run({QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), m_sample}).code == 0);
        Result r = run({QStringLiteral("overlap"), db});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.out.trimmed().endsWith(" 0.1"), r.out.constData()); // the default
        r = run({QStringLiteral("overlap"), db, QStringLiteral("0.25")});
        QVERIFY(r.code == 0);
        QVERIFY(run({QStringLiteral("overlap"), db}).out.trimmed().endsWith(" 0.25"));
        r = run({QStringLiteral("overlap"), db, QStringLiteral("1.5")});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains("agreement"), r.err.constData());
        QVERIFY(run({QStringLiteral("overlap"), path("missing.db")}).code != 0);
    }

    void timelineFormatsAndUsage()
    {
        const QString db = path("b.db");
        QCOMPARE(run({QStringLiteral("import"), db, QStringLiteral("--from-ground-truth"), m_sample}).code, 0);
        QCOMPARE(run({QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("label-studio"), QStringLiteral("-o"), path("ls.json")}).code, 0);
        QCOMPARE(QJsonDocument::fromJson(readAll(path("ls.json"))).array().size(), 3);
        QCOMPARE(run({QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("elan"), QStringLiteral("-o"), path("x.eaf")}).code, 0);
        QVERIFY(readAll(path("x.eaf")).contains("TIME_UNITS=\"milliseconds\""));
        QCOMPARE(run({QStringLiteral("export"), path("missing.db"), QStringLiteral("--format"), QStringLiteral("csv"), QStringLiteral("-o"), path("m.csv")}).code, 1);
        QCOMPARE(run({QStringLiteral("frobnicate")}).code, 2);
        QCOMPARE(run({}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliLabels)
#include "tst_clilabels.moc"
