#include "clirunner.h"
#include "testfiles.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

// `failurespot-cli realism` end to end on a small simulated file: the table, the JSON, the
// comparison of a file with a copy of itself (every statistic ok), and refused inputs.
class TestCliRealism : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_sim, m_copy;

    QString sample(const char *name)
    {
        return testfiles::writeSample(m_dir.filePath(QLatin1String(name)), testfiles::makeSample());
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_sim = m_dir.filePath(QStringLiteral("sim.h5"));
        const CliResult r = runCli({QStringLiteral("simulate"), QStringLiteral("--policy"), QStringLiteral("pi0"), QStringLiteral("--rollouts"),
                                    QStringLiteral("8"), QStringLiteral("--feature-dim"), QStringLiteral("16"), QStringLiteral("--no-frames"),
                                    QStringLiteral("-o"), m_sim});
        QVERIFY2(r.code == 0, r.err.constData());
        m_copy = m_dir.filePath(QStringLiteral("copy.h5"));
        QVERIFY(QFile::copy(m_sim, m_copy));
    }

    void tableHasAColumnPerFile()
    {
        const CliResult r = runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--against"), m_copy, QStringLiteral("--seeds"), QStringLiteral("1")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        const QString header = text.section(u'\n', 1, 1);
        QVERIFY2(header.startsWith(QLatin1String("statistic")) && header.contains(QLatin1String("sim.h5")) && header.contains(QLatin1String("copy.h5"))
                     && header.contains(QLatin1String("vs copy.h5")),
                 qPrintable(header));
        for (const char *row : {"1 SAFE-MLP AUROC seen, q = 0.1 ", "1 SAFE-MLP AUROC unseen, q = 1 ", "5 seen - unseen AUROC", "2 task share",
                                "3 effective dimension", "4 lag-1 autocorrelation", "6 STAC-Single AUROC", "per decile of t/T",
                                "summary sim.h5 vs copy.h5"})
            QVERIFY2(text.contains(QLatin1String(row)), row);
        // A file compared with itself is off nowhere.
        QVERIFY2(!text.contains(QLatin1String("off:")), qPrintable(text));
        QVERIFY2(r.err.contains("realism: sim.h5: training SAFE-MLP"), r.err.constData()); // progress on stderr
    }

    void jsonHasEveryValue()
    {
        const CliResult r = runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--against"), m_copy, QStringLiteral("--json"), QStringLiteral("--seeds"),
                                    QStringLiteral("2")});
        QVERIFY2(r.code == 0, r.err.constData());
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(r.out, &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonObject file = o[QStringLiteral("files")].toArray()[0].toObject();
        const QJsonObject real = o[QStringLiteral("real")].toArray()[0].toObject();
        QCOMPARE(file[QStringLiteral("trajectories")].toInt(), 80);
        const QJsonObject stats = file[QStringLiteral("statistics")].toObject();
        const QJsonObject early = stats[QStringLiteral("early.unseen.q0.25")].toObject();
        QCOMPARE(early[QStringLiteral("per_seed")].toArray().size(), 2);
        QCOMPARE(early[QStringLiteral("tolerance")].toObject()[QStringLiteral("amount")].toDouble(), 0.07);
        QCOMPARE(stats[QStringLiteral("effective_dimension")].toObject()[QStringLiteral("tolerance")].toObject()[QStringLiteral("kind")].toString(),
                 QStringLiteral("factor"));
        const double share = stats[QStringLiteral("task_share")].toObject()[QStringLiteral("value")].toDouble(-1);
        QVERIFY(share > 0.0 && share < 1.0);
        QCOMPARE(file[QStringLiteral("consistency_ratio_deciles")].toArray().size(), 10);
        // The same data give the same numbers, so every comparable statistic is ok.
        QCOMPARE(real[QStringLiteral("statistics")].toObject(), stats);
        const QJsonObject c = o[QStringLiteral("comparisons")].toArray()[0].toObject();
        QCOMPARE(c[QStringLiteral("off")].toInt(), 0);
        QVERIFY(c[QStringLiteral("ok")].toInt() >= 5);
        QCOMPARE(c[QStringLiteral("verdicts")].toObject()[QStringLiteral("task_share")].toString(), QStringLiteral("ok"));
    }

    void tooFewTasksIsNotAnError()
    {
        // One task: the protocol (some tasks seen, the rest unseen) cannot run; the rest is computed.
        testfiles::Sample oneTask = testfiles::makeSample();
        for (auto &t : oneTask.trajectories)
            t.taskId = 0;
        const QString path = testfiles::writeSample(m_dir.filePath(QStringLiteral("one-task.h5")), oneTask);
        const CliResult r = runCli({QStringLiteral("realism"), path, QStringLiteral("--seeds"), QStringLiteral("1")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.out.contains("1 and 5 n/a: the protocol needs at least 2 tasks"), r.out.constData());
        QVERIFY2(r.out.contains("2 task share of variance"), r.out.constData());
    }

    void refusesFilesWithoutOutcomesOrFeatures_data()
    {
        QTest::addColumn<QString>("remove");
        QTest::addColumn<QString>("field");
        QTest::newRow("no outcome") << QStringLiteral("@success") << QStringLiteral("success");
        QTest::newRow("no features") << QStringLiteral("vla/features") << QStringLiteral("vla/features");
    }

    void refusesFilesWithoutOutcomesOrFeatures()
    {
        QFETCH(QString, remove);
        QFETCH(QString, field);
        const QString path = sample(remove.startsWith(u'@') ? "no-outcome.h5" : "no-features.h5");
        if (remove.startsWith(u'@'))
            testfiles::removeAttribute(path, QStringLiteral("data/demo_2"), remove.mid(1));
        else
            testfiles::removeLink(path, QStringLiteral("data/demo_2/") + remove);
        // As a REAL too: every input is checked before any work.
        const CliResult r = runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--against"), path});
        QCOMPARE(r.code, 1);
        const QString message = QString::fromUtf8(r.err);
        QVERIFY2(message.contains(QFileInfo(path).fileName()) && message.contains(QLatin1String("demo_2")) && message.contains(field),
                 qPrintable(message));
        QVERIFY(r.out.isEmpty());
    }

    void usage()
    {
        QCOMPARE(runCli({QStringLiteral("realism")}).code, 2);
        QCOMPARE(runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--seeds"), QStringLiteral("0")}).code, 2);
        const CliResult help = runCli({QStringLiteral("realism"), QStringLiteral("--help")});
        QVERIFY(help.out.contains("max(1, ceil(q m))") && help.out.contains("factor of 2"));
    }
};

QTEST_GUILESS_MAIN(TestCliRealism)
#include "tst_clirealism.moc"
