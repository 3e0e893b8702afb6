#include "storetestlabels.h"

#include "store/agreement.h"

#include <QJsonArray>
#include <QTest>

using namespace failurespot;

// Agreement numbers checked against hand computations on tiny label sets.
class TestAgreement : public QObject
{
    Q_OBJECT

private:
    static Annotation label(const QString &trajectory, const QString &annotator, Outcome outcome, int tDev = -1, int tRec = -1,
                            AnnotationStatus status = AnnotationStatus::Labeled)
    {
        return storeTestLabel(QStringLiteral("fp"), trajectory, annotator, outcome, tDev, tRec, status);
    }

    static LabelSet set(const std::vector<std::pair<QString, int>> &lengths, std::vector<Annotation> annotations)
    {
        LabelSet s;
        s.datasets << QStringLiteral("fp");
        for (const auto &[key, T] : lengths)
            s.trajectories[QStringLiteral("fp")].push_back(TrajectoryRecord{key, 0, QString(), T, std::nullopt});
        s.annotations = std::move(annotations);
        return s;
    }

private Q_SLOTS:
    void twoAnnotatorsTwoTrajectories()
    {
        // t1 (T = 10): alice fails from 4 (6 failing steps), bob from 6 (4 failing steps).
        //   both 0: t0-3 (4), alice 1 bob 0: t4-5 (2), both 1: t6-9 (4).
        //   p_o = 0.8, p_e = 0.6 * 0.4 + 0.4 * 0.6 = 0.48, kappa = 0.32 / 0.52 = 8/13.
        // t2 (T = 4): alice clean success, bob recovered at 1, back at 3 -> bob 0 1 1 0.
        //   p_o = 0.5, p_e = 0 * 0.5 + 1 * 0.5 = 0.5, kappa = 0; no onset pair.
        // t3: carol's second label is skipped, so only one labeled annotation: left out.
        // Pooled 2x2 (A = alice): 00 = 6, 01 = 2, 10 = 2, 11 = 4, n = 14: p_o = 10/14,
        //   p_A1 = p_B1 = 6/14, p_e = (36 + 64) / 196, kappa = (140 - 100) / (196 - 100) = 5/12.
        const LabelSet s = set({{QStringLiteral("t1"), 10}, {QStringLiteral("t2"), 4}, {QStringLiteral("t3"), 5}},
                               {label(QStringLiteral("t1"), QStringLiteral("alice"), Outcome::Failure, 4),
                                label(QStringLiteral("t1"), QStringLiteral("bob"), Outcome::Failure, 6),
                                label(QStringLiteral("t2"), QStringLiteral("alice"), Outcome::CleanSuccess),
                                label(QStringLiteral("t2"), QStringLiteral("bob"), Outcome::Recovered, 1, 3),
                                label(QStringLiteral("t3"), QStringLiteral("alice"), Outcome::Failure, 1),
                                label(QStringLiteral("t3"), QStringLiteral("carol"), Outcome::Failure, 2, -1, AnnotationStatus::Skipped)});
        const AgreementReport r = computeAgreement(s);
        QCOMPARE(int(r.trajectories.size()), 2);
        const TrajectoryAgreement &t1 = r.trajectories[0];
        QCOMPARE(t1.trajectory, QStringLiteral("t1"));
        QCOMPARE(t1.annotators, (QStringList{QStringLiteral("alice"), QStringLiteral("bob")}));
        QCOMPARE(t1.onsetPairs, 1);
        QCOMPARE(*t1.meanTDevDiff, 2.0);
        QCOMPARE(*t1.medianTDevDiff, 2.0);
        QVERIFY(qAbs(*t1.kappa - 8.0 / 13.0) < 1e-12);
        QVERIFY(qAbs(t1.observedAgreement - 0.8) < 1e-12);
        const TrajectoryAgreement &t2 = r.trajectories[1];
        QCOMPARE(t2.onsetPairs, 0);
        QVERIFY(!t2.meanTDevDiff);
        QVERIFY(!t2.medianTDevDiff);
        QVERIFY(qAbs(*t2.kappa) < 1e-12);
        QCOMPARE(r.items, 14LL);
        QCOMPARE(r.onsetPairs, 1);
        QCOMPARE(*r.meanTDevDiff, 2.0);
        QVERIFY(qAbs(*r.kappa - 5.0 / 12.0) < 1e-12);
        QVERIFY(qAbs(r.observedAgreement - 10.0 / 14.0) < 1e-12);

        const QJsonObject json = agreementToJson(r);
        QVERIFY(json[QStringLiteral("trajectories")].toArray()[1].toObject()[QStringLiteral("mean_t_dev_diff")].isNull());
        QVERIFY(qAbs(json[QStringLiteral("overall")].toObject()[QStringLiteral("kappa")].toDouble() - 5.0 / 12.0) < 1e-12);
    }

    void perfectAgreementAndOneClass()
    {
        // Identical failure labels: kappa 1, difference 0. Two clean successes: every timestep
        // is 0 for both, chance agreement is 1 and kappa is undefined (null), not 1.
        const LabelSet s = set({{QStringLiteral("a"), 6}, {QStringLiteral("b"), 3}},
                               {label(QStringLiteral("a"), QStringLiteral("x"), Outcome::Failure, 2),
                                label(QStringLiteral("a"), QStringLiteral("y"), Outcome::Failure, 2),
                                label(QStringLiteral("b"), QStringLiteral("x"), Outcome::CleanSuccess),
                                label(QStringLiteral("b"), QStringLiteral("y"), Outcome::CleanSuccess)});
        const AgreementReport r = computeAgreement(s);
        QCOMPARE(int(r.trajectories.size()), 2);
        QCOMPARE(*r.trajectories[0].kappa, 1.0);
        QCOMPARE(*r.trajectories[0].meanTDevDiff, 0.0);
        QVERIFY(!r.trajectories[1].kappa);
        QCOMPARE(r.trajectories[1].observedAgreement, 1.0);
        // Pooled: 00 = 2 + 3, 11 = 4, n = 9: p_o = 1 and p_e < 1, so kappa 1.
        QCOMPARE(*r.kappa, 1.0);
        QCOMPARE(r.items, 9LL);
    }

    void threeAnnotatorsMedian()
    {
        // Onsets 1, 2, 4: pair differences 1, 3, 2 -> mean 2, median 2. Plus a second trajectory
        // with onsets 0 and 5 (difference 5): overall differences 1, 2, 3, 5 -> mean 2.75,
        // median 2.5.
        const LabelSet s = set({{QStringLiteral("a"), 6}, {QStringLiteral("b"), 6}},
                               {label(QStringLiteral("a"), QStringLiteral("x"), Outcome::Failure, 1),
                                label(QStringLiteral("a"), QStringLiteral("y"), Outcome::Failure, 2),
                                label(QStringLiteral("a"), QStringLiteral("z"), Outcome::Failure, 4),
                                label(QStringLiteral("b"), QStringLiteral("x"), Outcome::Failure, 0),
                                label(QStringLiteral("b"), QStringLiteral("y"), Outcome::Failure, 5)});
        const AgreementReport r = computeAgreement(s);
        QCOMPARE(r.trajectories[0].onsetPairs, 3);
        QCOMPARE(*r.trajectories[0].meanTDevDiff, 2.0);
        QCOMPARE(*r.trajectories[0].medianTDevDiff, 2.0);
        QCOMPARE(r.onsetPairs, 4);
        QCOMPARE(*r.meanTDevDiff, 2.75);
        QCOMPARE(*r.medianTDevDiff, 2.5);
        // 3 pairs x 6 steps + 1 pair x 6 steps.
        QCOMPARE(r.items, 24LL);
    }
};

QTEST_GUILESS_MAIN(TestAgreement)
#include "tst_agreement.moc"
