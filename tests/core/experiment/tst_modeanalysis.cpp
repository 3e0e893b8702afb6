#include "simulatedrollouts.h"

#include "data/rolloutdataset.h"
#include "data/rolloutwriter.h"
#include "experiment/modeanalysis.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace failurespot;

Q_DECLARE_METATYPE(failurespot::ModeSource)
Q_DECLARE_METATYPE(failurespot::TrajectoryInfo)
Q_DECLARE_METATYPE(failurespot::Annotation)

namespace {

Annotation label(Outcome outcome, int tDev, const QString &mode)
{
    Annotation a;
    a.outcome = outcome;
    a.tDev = tDev;
    a.status = AnnotationStatus::Labeled;
    a.failureMode = mode;
    return a;
}

TrajectoryInfo simulatedFailure()
{
    TrajectoryInfo t;
    t.numTimestamps = 100;
    t.hasSuccess = true;
    t.success = false;
    t.hasGroundTruth = true;
    t.gtTDev = 40;
    t.gtMode = QStringLiteral("stagnation");
    return t;
}

} // namespace

// Which source decides a trajectory's deviation, onset and mode, and the analysis end to end.
class TestModeAnalysis : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private Q_SLOTS:
    void resolution_data()
    {
        QTest::addColumn<TrajectoryInfo>("info");
        QTest::addColumn<bool>("labelled");
        QTest::addColumn<Annotation>("annotation");
        QTest::addColumn<bool>("deviating");
        QTest::addColumn<int>("onset");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<ModeSource>("source");

        const TrajectoryInfo failure = simulatedFailure();
        TrajectoryInfo success = failure;
        success.success = true;
        success.gtTDev = -1;
        success.gtMode = QStringLiteral("none");
        TrajectoryInfo plain = failure;
        plain.hasGroundTruth = false;
        plain.gtTDev = -1;
        plain.gtMode.clear();

        QTest::newRow("ground truth") << failure << false << Annotation() << true << 40 << QStringLiteral("stagnation") << ModeSource::GroundTruth;
        QTest::newRow("gt none is no mode") << success << false << Annotation() << false << -1 << QString() << ModeSource::GroundTruth;
        QTest::newRow("label wins: mode and onset")
            << failure << true << label(Outcome::Failure, 12, QStringLiteral("swinging")) << true << 12 << QStringLiteral("swinging") << ModeSource::Label;
        QTest::newRow("label wins: clean success") << failure << true << label(Outcome::CleanSuccess, -1, QString()) << false << -1 << QString()
                                                    << ModeSource::Label;
        QTest::newRow("label without a mode leaves it to discovery")
            << failure << true << label(Outcome::Recovered, 30, QString()) << true << 30 << QString() << ModeSource::Label;
        QTest::newRow("outcome only") << plain << false << Annotation() << true << -1 << QString() << ModeSource::Outcome;
    }

    void resolution()
    {
        QFETCH(TrajectoryInfo, info);
        QFETCH(bool, labelled);
        QFETCH(Annotation, annotation);
        const TrajectoryMode m = resolveTrajectoryMode(info, labelled ? &annotation : nullptr);
        QTEST(m.deviating, "deviating");
        QTEST(m.onset, "onset");
        QTEST(m.mode, "mode");
        QTEST(m.source, "source");
    }

    void labelsWinInTheAnalysis()
    {
        const QString path = m_dir.filePath(QStringLiteral("gt.h5"));
        simulatedrollouts::write(path, QStringLiteral("pi0"), 8);
        const auto dataset = openRolloutDataset(path);
        // Relabel the first stagnating failure as a drop, and one ground-truth failure as clean.
        int relabelled = -1, cleaned = -1;
        for (const TrajectoryInfo &t : dataset->trajectories()) {
            if (relabelled < 0 && !t.success && t.gtMode == QLatin1String("stagnation"))
                relabelled = t.index;
            else if (cleaned < 0 && !t.success && t.gtMode != QLatin1String("none"))
                cleaned = t.index;
        }
        QVERIFY(relabelled >= 0 && cleaned >= 0);
        ModeAnalysisOptions o;
        o.methods = {QStringLiteral("LogpZO")};
        o.labels[dataset->trajectory(relabelled).key] = label(Outcome::Failure, 5, QStringLiteral("drop"));
        o.labels[dataset->trajectory(cleaned).key] = label(Outcome::CleanSuccess, -1, QString());
        const ModeAnalysis a = analyseModes(*dataset, o);

        const TrajectoryMode &r = a.perTrajectory[size_t(relabelled)];
        QCOMPARE(r.mode, QStringLiteral("drop"));
        QCOMPARE(r.onset, 5);
        QCOMPARE(r.modeSource, ModeSource::Label);
        QVERIFY(!a.perTrajectory[size_t(cleaned)].deviating);
        std::map<QString, int> expected;
        for (const TrajectoryInfo &t : dataset->trajectories())
            if (t.index != cleaned && (t.index == relabelled || t.gtMode != QLatin1String("none")))
                ++expected[t.index == relabelled ? QStringLiteral("drop") : t.gtMode];
        // Failures without an injected mode get a discovered one; the rest keep label or truth.
        int total = 0;
        for (const ModeCount &c : a.counts) {
            const auto discovered = c.bySource.find(ModeSource::Discovery);
            QCOMPARE(c.count - (discovered == c.bySource.end() ? 0 : discovered->second), expected[c.mode]);
            total += c.count;
        }
        QCOMPARE(a.deviating, total);
        QCOMPARE(a.methods.size(), size_t(1));
        QVERIFY2(a.methods[0].applicable, qPrintable(a.methods[0].note));
        QCOMPARE(a.methods[0].modes.size(), a.counts.size());
        QCOMPARE(toJson(a).value(QStringLiteral("counts")).toArray().size(), qsizetype(a.counts.size()));
    }

    void withoutTimestampLabelsMethodsAreNotApplicable()
    {
        // The same rollouts written without any ground truth, as real recordings come.
        const QString path = m_dir.filePath(QStringLiteral("plain.h5"));
        const RolloutSimulator simulator(simulatedrollouts::options(QStringLiteral("pi0"), 8));
        {
            RolloutWriter writer(path, simulator.datasetInfo());
            int i = 0;
            simulator.run([&](SimulatedRollout &&r) {
                r.info.hasGroundTruth = false;
                r.info.gtTDev = r.info.gtTRec = -1;
                r.info.gtMode.clear();
                if (r.info.key.isEmpty())
                    r.info.key = QStringLiteral("demo_%1").arg(i);
                ++i;
                writer.writeTrajectory(r.info, r.data);
            });
            writer.finish();
        }
        const auto dataset = openRolloutDataset(path);
        ModeAnalysisOptions o;
        o.methods = {QStringLiteral("MLP"), QStringLiteral("LogpZO")};
        const ModeAnalysis a = analyseModes(*dataset, o);
        QVERIFY(!a.notes.isEmpty());
        QCOMPARE(a.methods.size(), size_t(2));
        QVERIFY(!a.methods[0].applicable);
        QVERIFY2(a.methods[0].note.contains(QLatin1String("timestamp labels")), qPrintable(a.methods[0].note));
        QVERIFY(a.methods[1].applicable);
        // Every failure deviates with an unknown onset; discovery names every one of them.
        int failures = 0;
        for (const TrajectoryInfo &t : dataset->trajectories())
            failures += !t.success;
        QCOMPARE(a.deviating, failures);
        for (const ModeCount &c : a.counts)
            QCOMPARE(c.bySource.at(ModeSource::Discovery), c.count);
        QVERIFY(renderModeMarkdown({a}).contains(QLatin1String("Not applicable: needs timestamp labels")));
    }
};

QTEST_GUILESS_MAIN(TestModeAnalysis)
#include "tst_modeanalysis.moc"
