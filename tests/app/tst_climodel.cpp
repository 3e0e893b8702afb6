#include "testfiles.h"

#include "model/detector.h"
#include "model/trajectorymethod.h"

#include <QFile>
#include "clirunner.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

// `signals`, `train` and `score` end to end on a small written file.
class TestCliModel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_sample;

    int run(const QStringList &arguments, QByteArray *err = nullptr)
    {
        const CliResult r = runCli(arguments);
        if (err)
            *err = r.err;
        return r.code;
    }
    static QList<QByteArray> lines(const QString &path)
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        QList<QByteArray> all = f.readAll().split('\n');
        while (!all.isEmpty() && all.last().isEmpty())
            all.removeLast();
        return all;
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_sample = testfiles::writeSample(m_dir.filePath(QStringLiteral("sample.h5")), testfiles::makeSample());
    }

    void signalsCsv()
    {
        const QString csv = m_dir.filePath(QStringLiteral("signals.csv"));
        QByteArray err;
        QCOMPARE(run({QStringLiteral("signals"), m_sample, QStringLiteral("--eta1"), QStringLiteral("0.5"), QStringLiteral("--eta2"), QStringLiteral("-0.25"), QStringLiteral("-o"), csv}, &err), 0);
        QVERIFY(err.contains("eta1 = 0.5, eta2 = -0.25"));
        const QList<QByteArray> rows = lines(csv);
        QCOMPARE(rows.first(), QByteArray("trajectory,t,c,r,r_exec,s,pseudo"));
        QCOMPARE(rows.size(), 1 + 6 + 5 + 7);
        double maxPseudo = 0.0, minPseudo = 1.0;
        for (qsizetype i = 1; i < rows.size(); ++i) {
            const QList<QByteArray> cells = rows[i].split(',');
            QCOMPARE(cells.size(), 7);
            maxPseudo = std::max(maxPseudo, cells[6].toDouble());
            minPseudo = std::min(minPseudo, cells[6].toDouble());
        }
        QCOMPARE(minPseudo, 0.0); // the 1st percentile maps to 0 ...
        QVERIFY(maxPseudo > 0.99); // ... and the 99th to about 1
        QVERIFY(rows[1].startsWith("demo1,0,0,")); // c_1 = 0
    }

    void trainScoreAndFineTune_data()
    {
        QTest::addColumn<QString>("model");
        QTest::addColumn<QString>("labels");
        for (const char *m : {"mlp", "lstm"})
            for (const char *l : {"weak", "timestamp", "trajectory", "cumulative"})
                QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(m), QLatin1String(l))))
                    << QString::fromLatin1(m) << QString::fromLatin1(l);
    }
    void trainScoreAndFineTune()
    {
        QFETCH(QString, model);
        QFETCH(QString, labels);
        const QString m = m_dir.filePath(model + labels + QStringLiteral(".fsmodel"));
        QStringList train{QStringLiteral("train"), m_sample, QStringLiteral("--model"), model, QStringLiteral("--labels"), labels,
                          QStringLiteral("--epochs"), QStringLiteral("3"), QStringLiteral("--hidden"), QStringLiteral("8"),
                          QStringLiteral("--validation"), QStringLiteral("0"), QStringLiteral("-o"), m};
        // Outcome BCE with either head; the default trajectory method is tested below.
        if (labels == QLatin1String("trajectory"))
            train << QStringLiteral("--method") << QStringLiteral("trajectory-labels");
        QCOMPARE(run(train), 0);
        const failurespot::Detector d = failurespot::Detector::load(m);
        QCOMPARE(d.config.inputDim, 8);
        const QString scores = m_dir.filePath(model + labels + QStringLiteral(".csv"));
        QCOMPARE(run({QStringLiteral("score"), m, m_sample, QStringLiteral("-o"), scores}), 0);
        const QList<QByteArray> rows = lines(scores);
        QCOMPARE(rows.first(), QByteArray("trajectory,t,score,p"));
        QCOMPARE(rows.size(), 1 + 18);
        // score is p_t, except for the cumulative loss (SAFE-MLP), whose score is s_t = sum p.
        QByteArray trajectory;
        double sum = 0.0;
        for (int r = 1; r < rows.size(); ++r) {
            const QList<QByteArray> cells = rows[r].split(',');
            QCOMPARE(cells.size(), 4);
            if (cells[0] != trajectory)
                sum = 0.0;
            trajectory = cells[0];
            const double score = cells[2].toDouble(), p = cells[3].toDouble();
            QVERIFY(p > 0.0 && p < 1.0);
            sum += p;
            QVERIFY2(std::abs(score - (labels == QLatin1String("cumulative") ? sum : p)) < 1e-5 * std::max(1.0, sum),
                     rows[r].constData());
        }
        const QString tuned = m_dir.filePath(model + labels + QStringLiteral("-tuned.fsmodel"));
        QCOMPARE(run({QStringLiteral("train"), m_sample, QStringLiteral("--labels"), QStringLiteral("timestamp"), QStringLiteral("--from"), m,
                      QStringLiteral("--epochs"), QStringLiteral("2"), QStringLiteral("--validation"), QStringLiteral("0"), QStringLiteral("-o"), tuned}),
                 0);
        QCOMPARE(failurespot::Detector::load(tuned).parent, m);
    }

    void trajectoryLabelsTrainTheRecommendedMethod()
    {
        // No timestamp labels needed: --labels trajectory trains the recommended transfer method
        // (one constant in core) unless --method names another.
        const QString m = m_dir.filePath(QStringLiteral("transfer.fsmodel"));
        const CliResult r = runCli({QStringLiteral("train"), m_sample, QStringLiteral("--labels"), QStringLiteral("trajectory"),
                                    QStringLiteral("--epochs"), QStringLiteral("3"), QStringLiteral("--hidden"), QStringLiteral("8"),
                                    QStringLiteral("--validation"), QStringLiteral("0"), QStringLiteral("-o"), m});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("method " + failurespot::recommendedTrajectoryMethod().toUtf8()), r.out.constData());
        const failurespot::Detector d = failurespot::Detector::load(m);
        QCOMPARE(d.method, failurespot::recommendedTrajectoryMethod());
        const failurespot::TrajectoryMethod expected = *failurespot::findTrajectoryMethod(d.method);
        QCOMPARE(d.method, QStringLiteral("TaskProject-MLP")); // the pre-registered rule's pick (docs/results.md)
        QCOMPARE(d.taskNormalizer.has_value(), expected.taskNormalization.has_value());
        QCOMPARE(d.taskProjection.has_value(), expected.taskProjection);
        QCOMPARE(d.scoresCumulatively(), expected.loss == failurespot::LabelSource::Cumulative);
        QCOMPARE(d.config.kind, expected.head.value_or(failurespot::DetectorKind::Mlp));
        // score maps each trajectory by its own task's statistics, as Detector::score with its task.
        const QString csv = m_dir.filePath(QStringLiteral("transfer.csv"));
        QCOMPARE(run({QStringLiteral("score"), m, m_sample, QStringLiteral("-o"), csv}), 0);
        const QList<QByteArray> rows = lines(csv);
        const testfiles::Sample sample = testfiles::makeSample();
        for (size_t k = 0; k < sample.trajectories.size(); ++k) {
            const Eigen::VectorXf want = sample.data[k].features.rows() ? d.score(sample.data[k].features, failurespot::taskKey(sample.trajectories[k].taskId))
                                                                          : Eigen::VectorXf();
            int t = 0;
            for (const QByteArray &row : rows) {
                const QList<QByteArray> cells = row.split(',');
                if (cells[0] != sample.trajectories[k].key.toUtf8())
                    continue;
                QVERIFY2(std::abs(cells[2].toDouble() - want[t]) < 1e-5 * std::max(1.0, double(want[t])), row.constData());
                ++t;
            }
            QCOMPARE(t, int(want.size()));
        }
    }

    void trajectoryMethodChoices_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("method");     // what the model records, when it trains
        QTest::addColumn<QByteArray>("message"); // what stderr says, when it is refused
        QTest::newRow("--method SAFE-LSTM") << QStringList{QStringLiteral("--method"), QStringLiteral("SAFE-LSTM")} << 0
                                            << QStringLiteral("SAFE-LSTM") << QByteArray();
        QTest::newRow("--method alone implies --labels trajectory") << QStringList{QStringLiteral("--method"), QStringLiteral("safe-mlp")}
                                                                   << 0 << QStringLiteral("SAFE-MLP") << QByteArray();
        QTest::newRow("--method taskproject-mlp") << QStringList{QStringLiteral("--method"), QStringLiteral("taskproject-mlp")} << 0
                                                  << QStringLiteral("TaskProject-MLP") << QByteArray();
        QTest::newRow("unknown method") << QStringList{QStringLiteral("--method"), QStringLiteral("nope")} << 2 << QString()
                                        << QByteArray("unknown --method 'nope'");
        QTest::newRow("--model against the method's head")
            << QStringList{QStringLiteral("--labels"), QStringLiteral("trajectory"), QStringLiteral("--model"), QStringLiteral("lstm")} << 2
            << QString() << QByteArray("trains a mlp head, not --model lstm");
        QTest::newRow("--method with other labels")
            << QStringList{QStringLiteral("--labels"), QStringLiteral("weak"), QStringLiteral("--method"), QStringLiteral("SAFE-MLP")} << 2
            << QString() << QByteArray("--method applies to --labels trajectory");
    }
    void trajectoryMethodChoices()
    {
        QFETCH(QStringList, options);
        QFETCH(int, code);
        QFETCH(QString, method);
        QFETCH(QByteArray, message);
        const QString m = m_dir.filePath(QStringLiteral("choice.fsmodel"));
        QFile::remove(m);
        const CliResult r = runCli(QStringList{QStringLiteral("train"), m_sample, QStringLiteral("--epochs"), QStringLiteral("2"),
                                               QStringLiteral("--hidden"), QStringLiteral("4"), QStringLiteral("--validation"),
                                               QStringLiteral("0"), QStringLiteral("-o"), m}
                                   + options);
        QCOMPARE(r.code, code);
        if (code != 0) {
            QVERIFY2(r.err.contains(message), r.err.constData());
            QVERIFY(!QFile::exists(m));
            return;
        }
        const failurespot::Detector d = failurespot::Detector::load(m);
        QCOMPARE(d.method, method);
        QCOMPARE(d.config.kind, *failurespot::findTrajectoryMethod(method)->head);
        QVERIFY(!d.taskNormalizer);
        QCOMPARE(d.taskProjection.has_value(), failurespot::findTrajectoryMethod(method)->taskProjection);
    }

    void scoringWithTheWrongWidthFails()
    {
        const QString m = m_dir.filePath(QStringLiteral("w.fsmodel"));
        QCOMPARE(run({QStringLiteral("train"), m_sample, QStringLiteral("--epochs"), QStringLiteral("1"), QStringLiteral("--hidden"), QStringLiteral("4"), QStringLiteral("-o"), m}), 0);
        const QString wide = m_dir.filePath(QStringLiteral("wide.h5"));
        testfiles::writeSample(wide, testfiles::makeSample(16));
        QByteArray err;
        QCOMPARE(run({QStringLiteral("score"), m, wide, QStringLiteral("-o"), m_dir.filePath(QStringLiteral("x.csv"))}, &err), 1);
        QVERIFY2(err.contains("F = 16, but the model expects F = 8"), err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliModel)
#include "tst_climodel.moc"
