#include "simulatedrollouts.h"

#include "experiment/experimentrunner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace failurespot;

// The experiment runner end to end on small simulated datasets: every method of Table 1 gets a
// cell, STAC is not applicable to OpenVLA, tables and scores are written, and a rerun reads
// the finished cells instead of recomputing them.
class TestExperiment : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_pi0, m_openvla;

    QString simulate(const char *policy)
    {
        return simulatedrollouts::write(m_dir.filePath(QLatin1String(policy) + QStringLiteral(".h5")), QLatin1String(policy), 8);
    }

    ExperimentPlan plan() const
    {
        ExperimentPlan p;
        p.datasets = {m_pi0, m_openvla};
        p.seeds = 1;
        p.outputDir = m_dir.filePath(QStringLiteral("out"));
        p.options.mlpEpochs = 3;
        p.options.safeMlpEpochs = 3;
        p.options.lstmEpochs = 2;
        p.options.fineTuneEpochs = 3;
        p.options.hidden = 16;
        p.options.actprobeHidden = 8;
        return p;
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_pi0 = simulate("pi0");
        m_openvla = simulate("openvla");
    }

    void overallTable()
    {
        int steps = 0;
        const QJsonObject results = runExperiments(plan(), [&](long long, long long, const QString &) {
                                        ++steps;
                                        return true;
                                    }).results;
        QVERIFY(steps >= 18);
        const QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
        QCOMPARE(datasets.size(), 2);
        const QJsonObject pi0 = datasets.value(QStringLiteral("pi0")).toObject();
        const QJsonObject openvla = datasets.value(QStringLiteral("openvla")).toObject();
        for (const QString &m : overallMethods()) {
            QVERIFY2(pi0.contains(m), qPrintable(m));
            QVERIFY2(pi0.value(m).toObject().value(QStringLiteral("applicable")).toBool(), qPrintable(m));
        }
        QVERIFY(!openvla.value(QStringLiteral("STAC")).toObject().value(QStringLiteral("applicable")).toBool(true));
        const QJsonObject auroc = pi0.value(QStringLiteral("FailureSpot-MLP")).toObject().value(QStringLiteral("metrics")).toObject()
                                      .value(QStringLiteral("unseen.timestamp_auroc")).toObject();
        const double mean = auroc.value(QStringLiteral("mean")).toDouble(-1);
        QVERIFY(mean >= 0.0 && mean <= 1.0);
        QCOMPARE(auroc.value(QStringLiteral("values")).toArray().size(), 1);
        QVERIFY(!pi0.value(QStringLiteral("FailureSpot-MLP")).toObject().value(QStringLiteral("unseen_alphas")).toArray().isEmpty());

        const QDir out(plan().outputDir);
        QVERIFY(QFile::exists(out.filePath(QStringLiteral("results.json"))));
        QFile tables(out.filePath(QStringLiteral("tables.md")));
        QVERIFY(tables.open(QIODevice::ReadOnly));
        const QByteArray md = tables.readAll();
        QVERIFY(md.contains("Table 1"));
        QVERIFY(md.contains("**"));
        QVERIFY(md.contains("| FailureSpot-LSTM |"));
        QFile scores(out.filePath(QStringLiteral("scores/pi0/failurespot-mlp/seed0.csv")));
        QVERIFY(scores.open(QIODevice::ReadOnly));
        QVERIFY(scores.readLine().startsWith("trajectory,split,task,success,t,score,p,y"));

        // SAFE-MLP is scored by s_t = sum_{tau<=t} p_tau, and its dump keeps p_t beside it.
        QFile safe(out.filePath(QStringLiteral("scores/pi0/safe-mlp/seed0.csv")));
        QVERIFY(safe.open(QIODevice::ReadOnly | QIODevice::Text));
        QCOMPARE(safe.readLine().trimmed(), QByteArray("trajectory,split,task,success,t,score,p,y"));
        QByteArray trajectory;
        double sum = 0.0;
        int rows = 0;
        bool grows = false;
        while (!safe.atEnd()) {
            const QList<QByteArray> c = safe.readLine().trimmed().split(',');
            QCOMPARE(c.size(), 8);
            if (c[0] != trajectory)
                sum = 0.0;
            trajectory = c[0];
            const double p = c[6].toDouble();
            sum += p;
            QVERIFY(p >= 0.0 && p <= 1.0);
            QVERIFY2(std::abs(c[5].toDouble() - sum) < 1e-4 * std::max(1.0, sum), c.join(',').constData());
            grows = grows || c[5].toDouble() > 1.0;
            ++rows;
        }
        QVERIFY(rows > 0);
        QVERIFY(grows); // a sum of probabilities over tens of steps passes 1 somewhere
    }

    void rerunReadsFinishedCells()
    {
        // Tamper with one finished cell: a rerun must report the stored value, proving the cell
        // was read back rather than recomputed.
        const QString cellPath = QDir(plan().outputDir).filePath(QStringLiteral("cells/pi0/mlp/seed0.json"));
        QFile f(cellPath);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject cell = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QJsonObject unseen = cell.value(QStringLiteral("unseen")).toObject();
        unseen.insert(QStringLiteral("timestamp_auroc"), 0.123);
        cell.insert(QStringLiteral("unseen"), unseen);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(cell).toJson());
        f.close();
        const QJsonObject results = runExperiments(plan()).results;
        const double v = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("pi0")).toObject().value(QStringLiteral("MLP"))
                             .toObject().value(QStringLiteral("metrics")).toObject().value(QStringLiteral("unseen.timestamp_auroc")).toObject()
                             .value(QStringLiteral("mean")).toDouble();
        QCOMPARE(v, 0.123);
    }

    void cancelStops()
    {
        ExperimentPlan p = plan();
        p.outputDir = m_dir.filePath(QStringLiteral("cancelled"));
        QVERIFY_THROWS_EXCEPTION(Cancelled, runExperiments(p, [](long long done, long long, const QString &) { return done < 2; }));
        QVERIFY(!QFile::exists(QDir(p.outputDir).filePath(QStringLiteral("results.json"))));
    }
};

QTEST_GUILESS_MAIN(TestExperiment)
#include "tst_experiment.moc"
