#include "clirunner.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"
#include "store/labelstore.h"

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <map>

namespace {

const QStringList kPolicies{QStringLiteral("pi0"), QStringLiteral("openvla")};
const QString kMethods = QStringLiteral("MLP,FailureSpot-MLP");
// Shorter training: the test checks the bookkeeping, not how well the detectors learn.

QJsonObject datasetEntry(const QJsonObject &modes, const QString &name)
{
    for (const QJsonValue &d : modes.value(QStringLiteral("datasets")).toArray())
        if (d.toObject().value(QStringLiteral("dataset")).toString() == name)
            return d.toObject();
    return {};
}

} // namespace

// `modes` end to end on a small simulated pi0 + OpenVLA pair.
class TestCliModes : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QStringList m_files;
    QJsonObject m_modes;
    CliResult m_run;

    QString output() const { return m_dir.filePath(QStringLiteral("out")); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (const QString &policy : kPolicies) {
            failurespot::SimulationOptions o;
            o.policy = policy;
            o.tasks = 10;
            // 10 rollouts per task leave at least four seen-task successes to calibrate on.
            o.rolloutsPerTask = 10;
            o.frameSize = 32;
            o.featureDim = 16;
            o.threads = 0;
            m_files << m_dir.filePath(policy + QStringLiteral(".h5"));
            failurespot::RolloutSimulator(o).write(m_files.back());
        }
        m_run = runCli(QStringList{QStringLiteral("modes")} + m_files +
                       QStringList{QStringLiteral("--methods"), kMethods, QStringLiteral("--epochs"), QStringLiteral("0.3"), QStringLiteral("-o"), output()});
        QVERIFY2(m_run.code == 0, m_run.err.constData());
        QFile f(output() + QStringLiteral("/modes.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        m_modes = QJsonDocument::fromJson(f.readAll()).object();
    }

    void writesEveryFile()
    {
        for (const char *name : {"modes.json", "modes.md", "modes-breakdown.png", "modes-delay.png"})
            QVERIFY2(QFile::exists(output() + u'/' + QLatin1String(name)), name);
        QFile md(output() + QStringLiteral("/modes.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        const QByteArray text = md.readAll();
        QVERIFY(text.contains("## pi0") && text.contains("## openvla") && text.contains("### openvla: FailureSpot-MLP"));
    }

    void countsAreTheSimulatorsModes_data()
    {
        QTest::addColumn<QString>("policy");
        for (const QString &p : kPolicies)
            QTest::newRow(qPrintable(p)) << p;
    }

    void countsAreTheSimulatorsModes()
    {
        QFETCH(QString, policy);
        const auto dataset = failurespot::openRolloutDataset(m_dir.filePath(policy + QStringLiteral(".h5")));
        std::map<QString, int> expected;
        for (const failurespot::TrajectoryInfo &t : dataset->trajectories())
            if (t.gtMode != QLatin1String("none"))
                ++expected[t.gtMode];
        const QJsonObject d = datasetEntry(m_modes, policy);
        QVERIFY(!d.isEmpty());
        std::map<QString, int> found;
        for (const QJsonValue &v : d.value(QStringLiteral("counts")).toArray()) {
            const QJsonObject c = v.toObject();
            // Failures without an injected mode get a discovered one; they are not ground truth.
            found[c.value(QStringLiteral("mode")).toString()] =
                c.value(QStringLiteral("sources")).toObject().value(QStringLiteral("ground truth")).toInt();
        }
        std::erase_if(found, [](const auto &e) { return e.second == 0; });
        QCOMPARE(found, expected);
        // The paper's finding, in the simulated ground truth.
        const QString dominant = policy == QLatin1String("pi0") ? QStringLiteral("repeated-grasp") : QStringLiteral("stagnation");
        QCOMPARE(std::max_element(found.begin(), found.end(), [](const auto &a, const auto &b) { return a.second < b.second; })->first, dominant);
    }

    void everyMethodHasARowPerMode()
    {
        for (const QString &policy : kPolicies) {
            const QJsonObject d = datasetEntry(m_modes, policy);
            QStringList modes;
            for (const QJsonValue &c : d.value(QStringLiteral("counts")).toArray())
                modes << c.toObject().value(QStringLiteral("mode")).toString();
            const QJsonArray methods = d.value(QStringLiteral("methods")).toArray();
            QCOMPARE(methods.size(), 2);
            for (const QJsonValue &m : methods) {
                const QJsonObject o = m.toObject();
                QVERIFY2(o.value(QStringLiteral("applicable")).toBool(), qPrintable(o.value(QStringLiteral("note")).toString()));
                QStringList rows;
                for (const QJsonValue &r : o.value(QStringLiteral("modes")).toArray())
                    rows << r.toObject().value(QStringLiteral("mode")).toString();
                QCOMPARE(rows, modes);
            }
            QCOMPARE(d.value(QStringLiteral("representatives")).toArray().size(), modes.size());
        }
    }

    void figuresAreImagesOfTheExpectedSize()
    {
        const QImage delay(output() + QStringLiteral("/modes-delay.png"));
        QCOMPARE(delay.size(), QSize(2400, 1600));
        QStringList modes;
        for (const QString &policy : kPolicies)
            for (const QJsonValue &c : datasetEntry(m_modes, policy).value(QStringLiteral("counts")).toArray())
                if (!modes.contains(c.toObject().value(QStringLiteral("mode")).toString()))
                    modes << c.toObject().value(QStringLiteral("mode")).toString();
        // The chart (800 logical pixels) plus a 150-pixel frame strip per mode and a margin, at ratio 2.
        const QImage breakdown(output() + QStringLiteral("/modes-breakdown.png"));
        QCOMPARE(breakdown.size(), QSize(2400, 2 * (800 + 150 * int(modes.size()) + 12)));
    }

    void badInputIsNamed_data()
    {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QByteArray>("named");
        QTest::newRow("missing file") << QStringList{m_dir.filePath(QStringLiteral("nope.h5"))} << QByteArray("nope.h5");
        QTest::newRow("unknown method") << QStringList{QStringLiteral("--methods"), QStringLiteral("MLP,Bogus")} << QByteArray("'Bogus'");
        QFile junk(m_dir.filePath(QStringLiteral("junk.fsdet")));
        junk.open(QIODevice::WriteOnly);
        junk.write("not a model");
        junk.close();
        QTest::newRow("bad model") << QStringList{QStringLiteral("--model"), junk.fileName()} << QByteArray("junk.fsdet");
    }

    void badInputIsNamed()
    {
        QFETCH(QStringList, extra);
        QFETCH(QByteArray, named);
        const QString out = m_dir.filePath(QStringLiteral("bad"));
        const CliResult r = runCli(QStringList{QStringLiteral("modes"), m_files[0]} + extra + QStringList{QStringLiteral("-o"), out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(named), r.err.constData());
        QVERIFY(!QFile::exists(out + QStringLiteral("/modes.json")));
    }

    void labelDatabaseWithoutTheDatasetFallsBackToGroundTruth()
    {
        const QString db = m_dir.filePath(QStringLiteral("labels.sqlite"));
        {
            failurespot::LabelStore store(db);
            QCOMPARE(store.datasets().size(), 0);
        }
        const QString out = m_dir.filePath(QStringLiteral("labelled"));
        const CliResult r = runCli({QStringLiteral("modes"), m_files[0], QStringLiteral("--methods"), QStringLiteral("MLP"), QStringLiteral("--epochs"), QStringLiteral("0.3"), QStringLiteral("--labels"), db,
                                    QStringLiteral("-o"), out});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.err.contains("no finished labels") && r.err.contains("pi0.h5"), r.err.constData());
        QVERIFY(QFile::exists(out + QStringLiteral("/modes.json")));
    }
};

QTEST_GUILESS_MAIN(TestCliModes)
#include "tst_climodes.moc"
