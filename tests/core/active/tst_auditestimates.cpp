#include "outcomeonlyfile.h"

#include "active/auditestimates.h"
#include "data/rolloutdataset.h"
#include "model/datasetarrays.h"

#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

// The Model tab's numbers on a case small enough to count by hand: eight audit trajectories of
// four steps, two failures from t = 2, scores chosen so that one healthy step outranks them.
class TestAuditEstimates : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<RolloutDataset> m_dataset;
    std::unique_ptr<DatasetArrays> m_data;
    AuditSet m_audit;
    std::vector<Eigen::VectorXf> m_scores;

    HumanLabel label(int i) const { return {i, i < 2, i < 2 ? 2 : -1, -1, {}, 20.0}; }

    KnownLabels labelsOf(const std::vector<int> &which) const
    {
        std::vector<HumanLabel> l;
        for (int i : which)
            l.push_back(label(i));
        return KnownLabels(l);
    }

private Q_SLOTS:
    void initTestCase()
    {
        std::vector<testing::OutcomeOnlyTrajectory> runs;
        for (int i = 0; i < 8; ++i)
            runs.push_back({4, i < 2, i < 2 ? 2 : -1});
        m_dataset = openRolloutDataset(testing::writeOutcomeOnlyFile(m_dir.filePath(QStringLiteral("eight.h5")), runs));
        m_data = std::make_unique<DatasetArrays>(loadDatasetArrays(*m_dataset, {}, false));
        m_audit.share = 1.0;
        m_audit.members = {0, 1, 2, 3, 4, 5, 6, 7};
        m_audit.isMember.assign(8, 1);
        for (int i = 0; i < 8; ++i) {
            Eigen::VectorXf s(4);
            if (i < 2)
                s << 0.1f, 0.2f, 0.9f, 0.8f;
            else if (i < 7)
                s << 0.1f + 0.01f * i, 0.2f + 0.01f * i, 0.3f + 0.01f * i, 0.4f + 0.01f * i;
            else
                s << 0.1f, 0.2f, 0.3f, 0.95f; // a success with one high step
            m_scores.push_back(s);
        }
    }

    void timestampAurocCountsEveryPair()
    {
        const KnownLabels all = labelsOf({0, 1, 2, 3, 4, 5, 6, 7});
        // 4 failing steps (0.9, 0.8, 0.9, 0.8) against 28 healthy ones: each beats all but 0.95.
        QCOMPARE(auditAurocValue(*m_data, m_audit, all, m_scores), 27.0 / 28.0);
        const AuditEstimates e = estimateOnAudit(*m_data, m_audit, all, m_scores, std::nullopt, 0.1, 0);
        QCOMPARE(e.members, 8);
        QCOMPARE(e.labeled, 8);
        QCOMPARE(e.neededForAuroc, 0);
        QCOMPARE(e.timestampAuroc.value, 27.0 / 28.0);
        QCOMPARE(e.timestampAuroc.n, 8);
        QVERIFY(e.timestampAuroc.low <= e.timestampAuroc.value && e.timestampAuroc.value <= e.timestampAuroc.high);
        QVERIFY(e.timestampAuroc.low < e.timestampAuroc.high); // resampling trajectories moves it
        // Trajectory AUROC: max 0.9 of each failure against the successes' maxima (0.42..0.46, 0.95).
        QCOMPARE(e.trajectoryAuroc, 10.0 / 12.0);
    }

    void tooFewAuditLabelsSayHowManyMore()
    {
        const AuditEstimates e = estimateOnAudit(*m_data, m_audit, labelsOf({0, 2, 3}), m_scores, std::nullopt, 0.1, 0);
        QCOMPARE(e.labeled, 3);
        QCOMPARE(e.neededForAuroc, kMinimumAuditLabels - 3);
        QVERIFY(!e.timestampAuroc.defined());
        const AuditEstimates healthy = estimateOnAudit(*m_data, m_audit, labelsOf({2, 3, 4, 5, 6}), m_scores, std::nullopt, 0.1, 0);
        QCOMPARE(healthy.neededForAuroc, 1);
        QVERIFY2(healthy.note.contains(QStringLiteral("one class")), qPrintable(healthy.note));
        // Labels outside the audit set never count.
        AuditSet half = m_audit;
        half.members = {0, 1, 2, 3};
        half.others = {4, 5, 6, 7};
        half.isMember = {1, 1, 1, 1, 0, 0, 0, 0};
        QCOMPARE(estimateOnAudit(*m_data, half, labelsOf({0, 1, 2, 3, 4, 5, 6, 7}), m_scores, std::nullopt, 0.1, 0).labeled, 4);
    }

    void alarmsJudgeEachSuccessWithoutItsOwnCurve()
    {
        const KnownLabels all = labelsOf({0, 1, 2, 3, 4, 5, 6, 7});
        const AuditBand band = calibrateOnAuditSuccesses(*m_data, m_audit, all, m_scores, 0.1, 0);
        QVERIFY2(band.band.has_value(), qPrintable(band.note));
        QVERIFY(band.note.contains(QStringLiteral("6 audit successes")));
        const AuditEstimates e = estimateOnAudit(*m_data, m_audit, all, m_scores, band.band, 0.1, 0);
        // Both failures cross the band (0.9 against successes below 0.47).
        QCOMPARE(e.alarms.recall.n, 2);
        QCOMPARE(e.alarms.recall.value, 1.0);
        // The success with a 0.95 step alarms once its own curve no longer widens the band.
        const std::optional<ConformalBand> without7 = calibrateOnAuditSuccesses(*m_data, m_audit, all, m_scores, 0.1, 0, 7).band;
        QVERIFY(without7 && without7->firstAlarm(m_scores[7]) >= 0);
        QVERIFY(e.alarms.precision.n >= 3);
        QCOMPARE(e.alarms.precision.value, 2.0 / e.alarms.precision.n);
        QVERIFY(e.alarms.precision.low <= e.alarms.precision.value && e.alarms.precision.value <= e.alarms.precision.high);
        // Fewer than 4 audit successes: no band, and the note says how many there are.
        AuditSet small = m_audit;
        small.members = {0, 1, 2, 3, 4};
        const AuditBand none = calibrateOnAuditSuccesses(*m_data, small, all, m_scores, 0.1, 0);
        QVERIFY(!none.band.has_value());
        QVERIFY2(none.note.contains(QStringLiteral("3 audit success")), qPrintable(none.note));
        // Unlabeled audit trajectories count by their recorded outcome: 6 successes without labels.
        QVERIFY(calibrateOnAuditSuccesses(*m_data, m_audit, labelsOf({}), m_scores, 0.1, 0).note.contains(QStringLiteral("6 audit")));
    }

    void groundTruthOnlyWhereNotTrainedOn()
    {
        std::vector<char> trainedOn(8, 0);
        trainedOn[0] = 1;
        const TruthEvaluation t = evaluateOnUntrainedTruth(*m_data, trainedOn, m_scores);
        QCOMPARE(t.trajectories, 7);
        // Trajectory 1's two failing steps against 26 healthy ones, each beaten only by 0.95.
        QCOMPARE(t.timestampAuroc, 25.0 / 26.0);
    }

    void stoppingHint_data()
    {
        QTest::addColumn<double>("now");
        QTest::addColumn<double>("then");
        QTest::addColumn<double>("secondsNow");
        QTest::addColumn<double>("secondsThen");
        QTest::addColumn<int>("missing");
        QTest::addColumn<double>("pointsPerHour");
        QTest::addColumn<QString>("says");
        const double nan = std::nan("");
        QTest::newRow("still paying") << 0.80 << 0.75 << 3600.0 << 1800.0 << 0 << 10.0 << QStringLiteral("+10.0 AUROC points per labeled hour");
        QTest::newRow("flat: consider stopping") << 0.751 << 0.75 << 7200.0 << 0.0 << 0 << 0.05 << QStringLiteral("consider stopping");
        QTest::newRow("worse") << 0.70 << 0.75 << 1200.0 << 0.0 << 0 << -15.0 << QStringLiteral("-15.0 AUROC points");
        QTest::newRow("too few rounds") << 0.8 << nan << 600.0 << 0.0 << 1 << nan << QStringLiteral("1 more round");
        QTest::newRow("no AUROC then") << 0.8 << nan << 600.0 << 0.0 << 0 << nan << QStringLiteral("do not give both models");
        QTest::newRow("no time added") << 0.8 << 0.7 << 600.0 << 600.0 << 0 << nan << QStringLiteral("no labeled time");
    }

    void stoppingHint()
    {
        QFETCH(double, now);
        QFETCH(double, then);
        QFETCH(double, secondsNow);
        QFETCH(double, secondsThen);
        QFETCH(int, missing);
        QFETCH(double, pointsPerHour);
        QFETCH(QString, says);
        const StoppingHint h = failurespot::stoppingHint(now, then, secondsNow, secondsThen, 2, missing, 12);
        QVERIFY2(h.sentence.contains(says), qPrintable(h.sentence));
        if (std::isnan(pointsPerHour))
            QVERIFY(std::isnan(h.pointsPerHour));
        else
            QVERIFY2(std::abs(h.pointsPerHour - pointsPerHour) < 1e-9, qPrintable(QString::number(h.pointsPerHour)));
    }
};

QTEST_GUILESS_MAIN(TestAuditEstimates)
#include "tst_auditestimates.moc"
