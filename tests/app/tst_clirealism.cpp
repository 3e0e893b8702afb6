#include "clirunner.h"
#include "testfiles.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

// `failurespot-cli realism` end to end on small simulated files: the table, the Markdown, the
// JSON with intervals, the comparison of a file with a copy of itself (every statistic
// consistent), replicates pooled into one column, one-task files (simulated and the real
// SO-101 episodes), and refused inputs.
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

    // A small pi0 file: `tasks` tasks of 8 rollouts, F = 16, no frames.
    QString simulate(const QString &name, int seed, int tasks = 10, int rollouts = 8)
    {
        const QString path = m_dir.filePath(name);
        const CliResult r = runCli({QStringLiteral("simulate"), QStringLiteral("--policy"), QStringLiteral("pi0"), QStringLiteral("--tasks"),
                                    QString::number(tasks), QStringLiteral("--rollouts"), QString::number(rollouts), QStringLiteral("--seed"),
                                    QString::number(seed), QStringLiteral("--feature-dim"), QStringLiteral("16"), QStringLiteral("--no-frames"),
                                    QStringLiteral("-o"), path});
        return r.code == 0 ? path : QString();
    }

    static QJsonObject parse(const QByteArray &json)
    {
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(json, &error).object();
        if (error.error != QJsonParseError::NoError)
            qWarning("%s", qPrintable(error.errorString()));
        return o;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_sim = simulate(QStringLiteral("sim.h5"), 0);
        QVERIFY(!m_sim.isEmpty());
        m_copy = m_dir.filePath(QStringLiteral("copy.h5"));
        QVERIFY(QFile::copy(m_sim, m_copy));
    }

    void tableHasAColumnPerFile()
    {
        // One seed (jsonHasEveryValue checks the seed intervals): 1 and 5 have none, the rest do.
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
        QVERIFY(text.section(QStringLiteral("bootstrap units (2, 3, 4, 6)"), 1).section(u'\n', 0, 0).trimmed().startsWith(QLatin1String("10 tasks")));
        // Every value with its interval, e.g. "0.412 [0.301, 0.523]".
        const QString share = text.section(QStringLiteral("2 task share of variance"), 1).section(u'\n', 0, 0);
        QVERIFY2(QRegularExpression(QStringLiteral("^\\s+\\d\\.\\d{3} \\[\\d\\.\\d{3}, \\d\\.\\d{3}\\]\\s")).match(share).hasMatch(), qPrintable(share));
        // A file compared with itself is inconsistent nowhere.
        QVERIFY2(!text.contains(QLatin1String("  neither\n")) && !text.contains(QLatin1String("inconsistent:")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("note: sim.h5 has 1 replicate file(s); a simulator claim needs at least 3 simulator seeds")),
                 qPrintable(text));
        QVERIFY2(r.err.contains("realism: sim.h5: training SAFE-MLP") && r.err.contains("realism: sim.h5: resampling"), r.err.constData());
    }

    void markdownIsATable()
    {
        const CliResult r = runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--against"), m_copy, QStringLiteral("--seeds"), QStringLiteral("1"),
                                    QStringLiteral("--markdown")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QStringList lines = QString::fromUtf8(r.out).split(u'\n');
        const qsizetype header = lines.indexOf(QStringLiteral("| statistic | sim.h5 | copy.h5 | vs copy.h5 |"));
        QVERIFY2(header > 0, r.out.constData());
        QCOMPARE(lines[header + 1], QStringLiteral("| --- | ---: | ---: | ---: |"));
        QVERIFY(lines[header + 2].startsWith(QLatin1String("| replicate files | 1 | 1 |")));
        // Four rows of sizes and units, then the 14 statistics, each with four cells.
        for (qsizetype k = header + 2; k < header + 2 + 4 + 14; ++k)
            QVERIFY2(lines[k].startsWith(QLatin1String("| ")) && lines[k].count(QLatin1String(" | ")) == 3, qPrintable(lines[k]));
        // One seed: no interval for 1 and 5 on either side, so they are not compared.
        QVERIFY2(r.out.contains("| 1 SAFE-MLP AUROC seen, q = 1 |") && r.out.contains("- summary sim.h5 vs copy.h5: 5 of 5 compared statistics consistent"),
                 r.out.constData());
        QVERIFY(r.out.contains("; 9 n/a"));
        QCOMPARE(runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--markdown"), QStringLiteral("--json")}).code, 2);
    }

    void jsonHasEveryValue()
    {
        const CliResult r = runCli({QStringLiteral("realism"), m_sim, QStringLiteral("--against"), m_copy, QStringLiteral("--json"), QStringLiteral("--seeds"),
                                    QStringLiteral("2")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = parse(r.out);
        const QJsonObject file = o[QStringLiteral("files")].toArray()[0].toObject();
        const QJsonObject real = o[QStringLiteral("real")].toArray()[0].toObject();
        QCOMPARE(file[QStringLiteral("trajectories")].toInt(), 80);
        QCOMPARE(file[QStringLiteral("resamples")].toInt(), 200);
        QCOMPARE(file[QStringLiteral("resample_unit")].toString(), QStringLiteral("tasks"));
        const QJsonObject stats = file[QStringLiteral("statistics")].toObject();
        const QJsonObject early = stats[QStringLiteral("early.unseen.q0.25")].toObject();
        QCOMPARE(early[QStringLiteral("per_seed")].toArray().size(), 2);
        QCOMPARE(early[QStringLiteral("interval_rule")].toString(), QStringLiteral("t over %1 seeds").arg(early[QStringLiteral("defined_seeds")].toInt()));
        const QJsonObject share = stats[QStringLiteral("task_share")].toObject();
        const double value = share[QStringLiteral("value")].toDouble(-1);
        const QJsonArray interval = share[QStringLiteral("interval")].toArray();
        QVERIFY(value > 0.0 && value < 1.0);
        QCOMPARE(interval.size(), 2);
        QVERIFY2(interval[0].toDouble() < value && value < interval[1].toDouble(), r.out.constData());
        QCOMPARE(share[QStringLiteral("interval_rule")].toString(), QStringLiteral("bootstrap over 10 tasks (200 resamples)"));
        QCOMPARE(stats[QStringLiteral("effective_dimension")].toObject()[QStringLiteral("interval")].toArray().size(), 2);
        QCOMPARE(file[QStringLiteral("consistency_ratio_deciles")].toArray().size(), 10);
        // The same data and the same bootstrap seed give the same numbers, so nothing is inconsistent.
        QCOMPARE(real[QStringLiteral("statistics")].toObject(), stats);
        const QJsonObject c = o[QStringLiteral("comparisons")].toArray()[0].toObject();
        QCOMPARE(c[QStringLiteral("inconsistent")].toInt(), 0);
        QVERIFY(c[QStringLiteral("consistent")].toInt() >= 5);
        const QJsonObject verdict = c[QStringLiteral("verdicts")].toObject()[QStringLiteral("task_share")].toObject();
        QCOMPARE(verdict[QStringLiteral("verdict")].toString(), QStringLiteral("consistent"));
        QVERIFY(verdict[QStringLiteral("real_in_file")].toBool() && verdict[QStringLiteral("file_in_real")].toBool());
    }

    void replicatesPoolIntoOneColumn()
    {
        const QString a = simulate(QStringLiteral("rep-1.h5"), 1), b = simulate(QStringLiteral("rep-2.h5"), 2);
        QVERIFY(!a.isEmpty() && !b.isEmpty());
        const CliResult r = runCli({QStringLiteral("realism"), QStringLiteral("--replicates"), QStringList{m_sim, a, b}.join(u','), QStringLiteral("--against"),
                                    m_copy, QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--json")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = parse(r.out);
        QCOMPARE(o[QStringLiteral("files")].toArray().size(), 1);
        const QJsonObject pooled = o[QStringLiteral("files")].toArray()[0].toObject();
        QCOMPARE(pooled[QStringLiteral("replicates")].toArray().size(), 3);
        QCOMPARE(pooled[QStringLiteral("trajectories")].toInt(), 240);
        // 1 over every replicate's seeds (3 x 1), 2 the mean over the replicates.
        const QJsonObject stats = pooled[QStringLiteral("statistics")].toObject();
        QCOMPARE(stats[QStringLiteral("early.seen.q1")].toObject()[QStringLiteral("per_seed")].toArray().size(), 3);
        const QJsonArray perReplicate = pooled[QStringLiteral("per_replicate")].toArray();
        QCOMPARE(perReplicate.size(), 3);
        double sum = 0.0;
        for (const QJsonValue &v : perReplicate)
            sum += v.toObject()[QStringLiteral("statistics")].toObject()[QStringLiteral("task_share")].toObject()[QStringLiteral("value")].toDouble();
        QVERIFY(std::abs(stats[QStringLiteral("task_share")].toObject()[QStringLiteral("value")].toDouble() - sum / 3.0) < 1e-12);
        // The first replicate is the REAL's copy: with the others pooled in, its task share lies
        // inside the pooled interval.
        const QJsonObject c = o[QStringLiteral("comparisons")].toArray()[0].toObject();
        QVERIFY(c[QStringLiteral("verdicts")].toObject()[QStringLiteral("task_share")].toObject()[QStringLiteral("real_in_file")].toBool());

        const CliResult text = runCli({QStringLiteral("realism"), QStringLiteral("--replicates"), QStringList{m_sim, a, b}.join(u','), QStringLiteral("--seeds"),
                                       QStringLiteral("1")});
        QVERIFY2(text.code == 0, text.err.constData());
        QVERIFY2(text.out.contains("sim.h5+rep-1.h5+rep-2.h5") && text.out.contains("replicate files  "), text.out.constData());
    }

    void replicatesOfOneSourceOnly_data()
    {
        QTest::addColumn<QString>("second");
        QTest::addColumn<QString>("message");
        QTest::newRow("the same file twice") << QStringLiteral("sim.h5") << QStringLiteral("given twice as a replicate");
        QTest::newRow("other tasks") << QStringLiteral("two-tasks.h5") << QStringLiteral("task_id");
    }

    void replicatesOfOneSourceOnly()
    {
        QFETCH(QString, second);
        QFETCH(QString, message);
        const QString other = second == QLatin1String("sim.h5") ? m_sim : simulate(second, 3, 2);
        QVERIFY(!other.isEmpty());
        const CliResult r = runCli({QStringLiteral("realism"), QStringLiteral("--replicates"), m_sim + u',' + other});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(qPrintable(message)) && r.err.contains(qPrintable(second)), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    void oneTaskSplitsItsRollouts()
    {
        // One task: SAFE-MLP is evaluated on held-out rollouts of that task (the seen rows);
        // unseen and the gap are not applicable, and the bootstrap draws trajectories.
        const QString path = simulate(QStringLiteral("one-task.h5"), 4, 1, 40);
        QVERIFY(!path.isEmpty());
        const CliResult r = runCli({QStringLiteral("realism"), path, QStringLiteral("--seeds"), QStringLiteral("2")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        const QString seen = text.section(QStringLiteral("1 SAFE-MLP AUROC seen, q = 1 "), 1).section(u'\n', 0, 0).trimmed();
        QVERIFY2(QRegularExpression(QStringLiteral("^(\\d+\\.\\d|--) .*\\(\\d\\)$")).match(seen).hasMatch(), qPrintable(seen));
        for (const char *row : {"1 SAFE-MLP AUROC unseen, q = 0.1 ", "1 SAFE-MLP AUROC unseen, q = 1 ", "5 seen - unseen AUROC (q = 1) "})
            QVERIFY2(text.section(QLatin1String(row), 1).section(u'\n', 0, 0).trimmed() == QLatin1String("n/a (one task)"), row);
        QVERIFY2(text.contains(QLatin1String("40 trajectories")) && text.contains(QLatin1String("2 task share of variance")), qPrintable(text));
    }

    void realOneTaskEpisodes()
    {
        // ../shared/data/act-so101: 40 real SO-101 episodes of one task, joint state and action
        // as features, no chunks.
        const QString path = QStringLiteral(FS_SHARED_DATA_DIR "/act-so101/act_so101_failures.h5");
        if (!QFileInfo::exists(path))
            QSKIP("../shared/data/act-so101 is absent: the real one-task file is not checked");
        const CliResult r = runCli({QStringLiteral("realism"), path, QStringLiteral("--seeds"), QStringLiteral("2"), QStringLiteral("--json")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject file = parse(r.out)[QStringLiteral("files")].toArray()[0].toObject();
        QCOMPARE(file[QStringLiteral("trajectories")].toInt(), 40);
        QCOMPARE(file[QStringLiteral("tasks")].toInt(), 1);
        QCOMPARE(file[QStringLiteral("resample_unit")].toString(), QStringLiteral("trajectories"));
        const QJsonObject stats = file[QStringLiteral("statistics")].toObject();
        const QJsonObject seen = stats[QStringLiteral("early.seen.q1")].toObject();
        QVERIFY(seen[QStringLiteral("applicable")].toBool());
        QCOMPARE(seen[QStringLiteral("defined_seeds")].toInt(), 2); // 6 of the 16 held-out episodes failed
        QCOMPARE(stats[QStringLiteral("gap")].toObject()[QStringLiteral("reason")].toString(), QStringLiteral("n/a (one task)"));
        QCOMPARE(stats[QStringLiteral("smoothness")].toObject()[QStringLiteral("interval")].toArray().size(), 2);
        QCOMPARE(stats[QStringLiteral("stac_auroc")].toObject()[QStringLiteral("applicable")].toBool(), false);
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
        QCOMPARE(runCli({QStringLiteral("realism"), QStringLiteral("--replicates"), QStringLiteral(",")}).code, 2);
        const CliResult help = runCli({QStringLiteral("realism"), QStringLiteral("--help")});
        QVERIFY(help.out.contains("max(1, ceil(q m))") && help.out.contains("--replicates") && help.out.contains("inside REAL's"));
    }
};

QTEST_GUILESS_MAIN(TestCliRealism)
#include "tst_clirealism.moc"
