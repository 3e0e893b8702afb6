#include "testfiles.h"

#include <QFile>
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
        csv.replace(",simulated,,,0,simulated,", ",bob,,,0,human,");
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
