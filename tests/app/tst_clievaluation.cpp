#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "clirunner.h"

#include <QTemporaryDir>
#include <QTest>

// `band`, `metrics` and `select` end to end on hand-made score and label files.
class TestCliEvaluation : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    int run(const QStringList &arguments, QByteArray *out = nullptr, QByteArray *err = nullptr)
    {
        const CliResult r = runCli(arguments);
        if (out)
            *out = r.out;
        if (err)
            *err = r.err;
        return r.code;
    }
    QString write(const char *name, const QByteArray &text)
    {
        const QString path = m_dir.filePath(QLatin1String(name));
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(text);
        return path;
    }

private Q_SLOTS:
    void metricsMatchHandComputedValues()
    {
        // s1..s4 are calibration successes with identical curves, so the band is that curve
        // (0.2) at every alpha; "ok" and "bad" are evaluated.
        QByteArray scores = "trajectory,t,p\n";
        for (const char *s : {"s1", "s2", "s3", "s4"})
            scores += QByteArray(s) + ",0,0.2\n" + s + ",1,0.2\n";
        scores += "ok,0,0.1\nok,1,0.15\nbad,0,0.1\nbad,1,0.3\nbad,2,0.8\nbad,3,0.9\n";
        const QString s = write("scores.csv", scores);
        const QString l = write("labels.csv", "trajectory,task,success,t_dev,t_rec\nok,0,1,,\nbad,0,0,2,\n");
        QByteArray out;
        QCOMPARE(run({QStringLiteral("metrics"), s, l, QStringLiteral("--calibration"), QStringLiteral("s1,s2,s3,s4"), QStringLiteral("--json")}, &out), 0);
        const QJsonObject o = QJsonDocument::fromJson(out).object();
        QCOMPARE(o[QStringLiteral("timestamp_auroc")].toDouble(), 1.0);
        QCOMPARE(o[QStringLiteral("trajectory_auroc")].toDouble(), 1.0);
        const QJsonArray alphas = o[QStringLiteral("alphas")].toArray();
        QCOMPARE(alphas.size(), 15);
        const QJsonObject first = alphas[0].toObject();
        // Alarms where p >= 0.2: bad at t = 1, 2, 3 -> TPR 1, TNR 3/4; tau = 1 of 4.
        QCOMPARE(first[QStringLiteral("tpr_timestep")].toDouble(), 1.0);
        QCOMPARE(first[QStringLiteral("tnr_timestep")].toDouble(), 0.75);
        QCOMPARE(first[QStringLiteral("mean_detected_onset")].toDouble(), 0.25);
        QCOMPARE(o[QStringLiteral("quantile")].toString(), QStringLiteral("linear"));
    }

    void bandExplainsItself()
    {
        QByteArray scores = "trajectory,t,p\n";
        for (int i = 0; i < 10; ++i)
            scores += QStringLiteral("c%1,0,%2\nc%1,1,%2\n").arg(i).arg(0.05 * i).toUtf8();
        const QString s = write("band-scores.csv", scores);
        const QString explain = m_dir.filePath(QStringLiteral("band.json"));
        QCOMPARE(run({QStringLiteral("band"), s, QStringLiteral("--calibration"), QStringLiteral("c0,c1,c2,c3,c4,c5,c6,c7,c8,c9"),
                      QStringLiteral("--alpha"), QStringLiteral("0.2"), QStringLiteral("--explain"), explain}),
                 0);
        QFile f(explain);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(o[QStringLiteral("Y1")].toArray().size(), 3);
        QCOMPARE(o[QStringLiteral("Y2")].toArray().size(), 7);
        QCOMPARE(o[QStringLiteral("quantile")].toString(), QStringLiteral("rank"));
        // band = mu + h sigma, checked from the written values.
        const double mu = o[QStringLiteral("mu")].toArray()[0].toDouble(), sigma = o[QStringLiteral("sigma")].toArray()[0].toDouble();
        QVERIFY(std::abs(o[QStringLiteral("band")].toArray()[0].toDouble() - (mu + o[QStringLiteral("h")].toDouble() * sigma)) < 1e-9);
    }

    void badInputIsNamed()
    {
        const QString s = write("bad-scores.csv", "trajectory,t,p\nx,0,0.5\nx,2,nan\n");
        const QString l = write("bad-labels.csv", "trajectory,task,success,t_dev,t_rec\nx,0,0,,\n");
        QByteArray err;
        QCOMPARE(run({QStringLiteral("metrics"), s, l}, nullptr, &err), 1);
        QVERIFY2(err.contains("field 'p'") && err.contains("bad-scores.csv"), err.constData());
        const QString gap = write("gap-scores.csv", "trajectory,t,p\nx,0,0.5\nx,2,0.1\n");
        QCOMPARE(run({QStringLiteral("metrics"), gap, l}, nullptr, &err), 1);
        QVERIFY2(err.contains("gap-scores.csv") && err.contains("1 is missing"), err.constData());
        const QString good = write("good-scores.csv", "trajectory,t,p\nx,0,0.5\nx,1,0.1\n");
        QCOMPARE(run({QStringLiteral("metrics"), good, l}, nullptr, &err), 1);
        QVERIFY2(err.contains("bad-labels.csv") && err.contains("needs its onset"), err.constData());
        const QString fewer = write("few.csv", "trajectory,t,p\na,0,0.1\nb,0,0.2\n");
        QCOMPARE(run({QStringLiteral("band"), fewer, QStringLiteral("--calibration"), QStringLiteral("a,b"), QStringLiteral("--alpha"),
                      QStringLiteral("0.1"), QStringLiteral("--explain"), m_dir.filePath(QStringLiteral("x.json"))},
                     nullptr, &err),
                 1);
        QVERIFY2(err.contains("at least 4"), err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliEvaluation)
#include "tst_clievaluation.moc"
