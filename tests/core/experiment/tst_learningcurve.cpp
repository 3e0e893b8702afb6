#include "simulatedrollouts.h"

#include "active/activelearning.h"
#include "data/dataerror.h"
#include "data/rolloutdataset.h"
#include "data/rolloutwriter.h"
#include "experiment/learningcurverunner.h"
#include "experiment/learningcurvesummary.h"
#include "experiment/pairedstatistics.h"
#include "store/datasetregistration.h"
#include "store/labelstore.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace failurespot;

// The learning-curve runner on a small simulated file: the machinery tells a strategy that
// takes the failures first from random, curves resume from their cells, the summary's numbers
// are the documented ones, and bad plans fail before anything is written.
class TestLearningCurve : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_file;

    LearningCurvePlan plan(const QString &out) const
    {
        LearningCurvePlan p;
        p.datasets = {m_file};
        p.strategies = {QStringLiteral("random"), kOracleStrategy};
        p.seeds = 3;
        p.roundFraction = 0.05;
        p.maxFraction = 0.4;
        p.outputDir = m_dir.filePath(out);
        p.options.mlpEpochs = 8;
        p.options.fineTuneEpochs = 8;
        p.options.hidden = 16;
        return p;
    }

    static double area(const QJsonObject &results, const QString &strategy, const QString &dataset = QStringLiteral("pi0"))
    {
        return results.value(QStringLiteral("datasets")).toObject().value(dataset).toObject()
            .value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
            .value(QStringLiteral("summary")).toObject().value(strategy).toObject()
            .value(QStringLiteral("seen.timestamp_auroc")).toObject().value(QStringLiteral("area")).toObject()
            .value(QStringLiteral("mean")).toDouble(std::nan(""));
    }

    // A file without ground truth: a copy of the simulated one with outcomes only.
    QString outcomesOnlyFile() const
    {
        const QString noTruth = m_dir.filePath(QStringLiteral("no-truth.h5"));
        if (QFile::exists(noTruth))
            return noTruth;
        auto source = openRolloutDataset(m_file);
        RolloutWriter writer(noTruth, source->info());
        for (int i = 0; i < source->size(); ++i) {
            TrajectoryInfo info = source->trajectory(i);
            info.hasGroundTruth = false;
            writer.writeTrajectory(info, source->loadTrajectory(i));
        }
        writer.finish();
        return noTruth;
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_file = simulatedrollouts::write(m_dir.filePath(QStringLiteral("pi0.h5")), QStringLiteral("pi0"), 30);
    }

    void scheduleRoundsToNearest()
    {
        const std::vector<int> expected = {2, 5, 7, 9, 11, 14, 16, 18, 20, 23, 25, 27, 29, 32, 34, 36};
        QCOMPARE(labelSchedule(90, 0.025, 0.4), expected);
        QCOMPARE(labelSchedule(10, 0.05, 0.4), (std::vector<int>{1, 2, 3, 4})); // 0.5 rounds up, empty rounds skipped
        QVERIFY(labelSchedule(0, 0.025, 0.4).empty());
    }

    void failuresFirstBeatsRandomAndCurvesResume()
    {
        const LearningCurvePlan p = plan(QStringLiteral("curves"));
        const QJsonObject first = runLearningCurves(p).results;
        const double oracle = area(first, kOracleStrategy), random = area(first, QStringLiteral("random"));
        QVERIFY2(oracle > random + 0.01, qPrintable(QStringLiteral("oracle %1, random %2").arg(oracle).arg(random)));
        QVERIFY(QFile::exists(p.outputDir + QStringLiteral("/learning-curves.json")));
        QVERIFY(QFile::exists(p.outputDir + QStringLiteral("/learning-curves.md")));

        // Resume: a kept cell is read back (its marker survives), a deleted one is recomputed
        // to the same numbers, a corrupt one is recomputed.
        const QString cells = p.outputDir + QStringLiteral("/cells/pi0/learning-curve/weak/");
        QFile kept(cells + QStringLiteral("random/seed1.json"));
        QVERIFY(kept.open(QIODevice::ReadOnly));
        QJsonObject cell = QJsonDocument::fromJson(kept.readAll()).object();
        kept.close();
        cell.insert(QStringLiteral("seconds"), -123.0);
        QVERIFY(kept.open(QIODevice::WriteOnly | QIODevice::Truncate));
        kept.write(QJsonDocument(cell).toJson());
        kept.close();
        QVERIFY(QFile::remove(cells + QStringLiteral("oracle/seed0.json")));
        QFile corrupt(cells + QStringLiteral("oracle/seed2.json"));
        QVERIFY(corrupt.open(QIODevice::WriteOnly | QIODevice::Truncate));
        corrupt.write("{ not json");
        corrupt.close();
        const QJsonObject second = runLearningCurves(p).results;
        const QJsonObject weak = second.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("pi0")).toObject()
                                     .value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                     .value(QStringLiteral("curves")).toObject();
        QCOMPARE(weak.value(QStringLiteral("random")).toObject().value(QStringLiteral("1")).toObject().value(QStringLiteral("seconds")).toDouble(), -123.0);
        QCOMPARE(area(second, kOracleStrategy), oracle);
        QCOMPARE(area(second, QStringLiteral("random")), random);
    }

    void summaryByHand()
    {
        // Two seeds, labels 0, 2, 4. Random: 0.5 0.6 0.8 and 0.6 0.6 0.6; x: 0.5 0.8 0.8 and 0.6 0.7 0.9.
        auto curve = [](std::vector<double> v) {
            QJsonArray points;
            for (size_t k = 0; k < v.size(); ++k)
                points.append(QJsonObject{{QStringLiteral("labels"), int(2 * k)},
                                          {QStringLiteral("seen"), QJsonObject{{QStringLiteral("timestamp_auroc"), v[k]}}}});
            return QJsonObject{{QStringLiteral("points"), points}};
        };
        const QJsonObject curves{{QStringLiteral("random"), QJsonObject{{QStringLiteral("0"), curve({0.5, 0.6, 0.8})}, {QStringLiteral("1"), curve({0.6, 0.6, 0.6})}}},
                                 {QStringLiteral("x"), QJsonObject{{QStringLiteral("0"), curve({0.5, 0.8, 0.8})}, {QStringLiteral("1"), curve({0.6, 0.7, 0.9})}}}};
        QJsonObject results{{QStringLiteral("datasets"),
                             QJsonObject{{QStringLiteral("d"), QJsonObject{{QStringLiteral("starts"), QJsonObject{{QStringLiteral("weak"), QJsonObject{{QStringLiteral("curves"), curves}}}}}}}}}};
        summariseLearningCurves(results);
        const QJsonObject x = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("d")).toObject()
                                  .value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                  .value(QStringLiteral("summary")).toObject().value(QStringLiteral("x")).toObject()
                                  .value(QStringLiteral("seen.timestamp_auroc")).toObject();
        // Areas: x (0.65 + 0.8) / 2 = 0.725 and (0.65 + 0.8) / 2 = 0.725; random 0.625 and 0.6.
        const QJsonArray areas = x.value(QStringLiteral("area")).toObject().value(QStringLiteral("values")).toArray();
        QCOMPARE(areas.size(), 2);
        QVERIFY(std::abs(areas[0].toDouble() - 0.725) < 1e-12 && std::abs(areas[1].toDouble() - 0.725) < 1e-12);
        // Targets 0.95 x random's last: 0.76 and 0.57. x reaches them at 2 and 0 labels, random at
        // 4 and 0: the ratio is (2 + 0) / (4 + 0) = 0.5.
        const QJsonObject labels = x.value(QStringLiteral("labels_to_95")).toObject();
        QCOMPARE(labels.value(QStringLiteral("values")).toArray(), (QJsonArray{2.0, 0.0}));
        QCOMPARE(labels.value(QStringLiteral("ratio_to_random")).toDouble(), 0.5);
        const QJsonObject vs = x.value(QStringLiteral("vs_random")).toObject();
        QCOMPARE(vs.value(QStringLiteral("wins")).toInt(), 2);
        QVERIFY(std::abs(vs.value(QStringLiteral("mean")).toDouble() - 0.1125) < 1e-12);
        QCOMPARE(vs.value(QStringLiteral("sign_test_p")).toDouble(), 0.5); // 2 of 2: 2 x (1/4)
        QCOMPARE(results.value(QStringLiteral("winner")).toObject().value(QStringLiteral("weak")).toObject()
                     .value(QStringLiteral("strategy")).toString(), QStringLiteral("x"));
    }

    void minutesAxisByHand()
    {
        // One seed. Random spends 1 minute per round (0, 1, 2), x 2 minutes (0, 2, 4): both are
        // compared over the first 2 minutes every curve covers.
        auto curve = [](std::vector<double> minutes, std::vector<double> v) {
            QJsonArray points;
            for (size_t k = 0; k < v.size(); ++k)
                points.append(QJsonObject{{QStringLiteral("labels"), int(2 * k)}, {QStringLiteral("minutes"), minutes[k]},
                                          {QStringLiteral("seen"), QJsonObject{{QStringLiteral("timestamp_auroc"), v[k]}}}});
            return QJsonObject{{QStringLiteral("points"), points}};
        };
        const QJsonObject curves{{QStringLiteral("random"), QJsonObject{{QStringLiteral("0"), curve({0, 1, 2}, {0.5, 0.7, 0.8})}}},
                                 {QStringLiteral("x"), QJsonObject{{QStringLiteral("0"), curve({0, 2, 4}, {0.5, 0.9, 0.9})}}}};
        QJsonObject results{{QStringLiteral("datasets"),
                             QJsonObject{{QStringLiteral("d"), QJsonObject{{QStringLiteral("starts"), QJsonObject{{QStringLiteral("weak"), QJsonObject{{QStringLiteral("curves"), curves}}}}}}}}}};
        summariseLearningCurves(results);
        const QJsonObject summary = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("d")).toObject()
                                        .value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                        .value(QStringLiteral("summary")).toObject();
        auto seen = [&](const QString &strategy) {
            return summary.value(strategy).toObject().value(QStringLiteral("seen.timestamp_auroc")).toObject();
        };
        // Random over [0, 2]: (0.6 + 0.75) / 2 = 0.675; x over [0, 2]: (0.5 + 0.9) / 2 = 0.7.
        const double randomArea = seen(QStringLiteral("random")).value(QStringLiteral("area_minutes")).toObject().value(QStringLiteral("mean")).toDouble();
        const double xArea = seen(QStringLiteral("x")).value(QStringLiteral("area_minutes")).toObject().value(QStringLiteral("mean")).toDouble();
        QVERIFY2(std::abs(randomArea - 0.675) < 1e-12, qPrintable(QString::number(randomArea)));
        QVERIFY2(std::abs(xArea - 0.7) < 1e-12, qPrintable(QString::number(xArea)));
        // Random's final 0.8: x reaches it at 2 minutes, random at 2: ratio 1. Over labels x
        // reaches 0.95 x 0.8 = 0.76 at 2 labels, random at 4.
        const QJsonObject toFinal = seen(QStringLiteral("x")).value(QStringLiteral("minutes_to_random_final")).toObject();
        QCOMPARE(toFinal.value(QStringLiteral("values")).toArray(), QJsonArray{2.0});
        QCOMPARE(toFinal.value(QStringLiteral("ratio_to_random")).toDouble(), 1.0);
        QCOMPARE(seen(QStringLiteral("x")).value(QStringLiteral("labels_to_95")).toObject().value(QStringLiteral("ratio_to_random")).toDouble(), 0.5);
    }

    void outcomesRevealedWithoutTimestamps()
    {
        // Data without timestamps: the rounds reveal outcomes, the trajectory AUROC is measured.
        LearningCurvePlan p = plan(QStringLiteral("outcomes"));
        p.datasets = {outcomesOnlyFile()};
        p.revealOutcomes = true;
        p.seeds = 1;
        const QJsonObject results = runLearningCurves(p).results;
        QCOMPARE(results.value(QStringLiteral("reveal")).toString(), QStringLiteral("outcomes"));
        const QJsonObject entry = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("no-truth")).toObject();
        QVERIFY2(entry.value(QStringLiteral("labels")).toString().contains(QLatin1String("outcomes")), qPrintable(entry.value(QStringLiteral("labels")).toString()));
        const QJsonArray points = entry.value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                      .value(QStringLiteral("curves")).toObject().value(QStringLiteral("random")).toObject()
                                      .value(QStringLiteral("0")).toObject().value(QStringLiteral("points")).toArray();
        QVERIFY(points.last().toObject().value(QStringLiteral("seen")).toObject().value(QStringLiteral("trajectory_auroc")).isDouble());
        // Outcomes and a label database at once are refused.
        p.labelDatabase = m_dir.filePath(QStringLiteral("none.db"));
        p.outputDir = m_dir.filePath(QStringLiteral("outcomes-and-db"));
        QVERIFY_THROWS_EXCEPTION(DataError, runLearningCurves(p));
    }

    void holmAndTTestByHand()
    {
        // Holm on 0.01, 0.04, 0.03, NaN (m = 3): sorted 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 -> max 0.06.
        const std::vector<double> adjusted = holmAdjust({0.01, 0.04, 0.03, std::nan("")});
        QVERIFY(std::abs(adjusted[0] - 0.03) < 1e-12);
        QVERIFY(std::abs(adjusted[2] - 0.06) < 1e-12);
        QVERIFY(std::abs(adjusted[1] - 0.06) < 1e-12);
        QVERIFY(std::isnan(adjusted[3]));
        // t = mean / (sd / sqrt n) for 1, 2, 3: mean 2, sd 1, t = 2 sqrt 3 = 3.464 on 2 df: p = 0.0742
        // (scipy.stats.ttest_1samp([1, 2, 3], 0).pvalue = 0.07417990022744853).
        QVERIFY2(std::abs(pairedTTestPValue({1.0, 2.0, 3.0}) - 0.07417990022744853) < 1e-9,
                 qPrintable(QString::number(pairedTTestPValue({1.0, 2.0, 3.0}), 'g', 15)));
        // Large df tends to the normal: t = 1.96 on 10,000 df gives p close to 0.05.
        QVERIFY(std::abs(studentTwoSidedP(1.96, 1e4) - 0.05) < 1e-3);
        QCOMPARE(pairedTTestPValue({0.5}), 1.0);
    }

    void oneTaskDatasetSplitsRollouts()
    {
        // The simulated file's first task alone, as a lab that labels one task at a time has it.
        const QString oneTask = m_dir.filePath(QStringLiteral("one-task.h5"));
        {
            auto source = openRolloutDataset(m_file);
            RolloutWriter writer(oneTask, source->info());
            const int task = source->trajectory(0).taskId;
            for (int i = 0; i < source->size(); ++i)
                if (source->trajectory(i).taskId == task)
                    writer.writeTrajectory(source->trajectory(i), source->loadTrajectory(i));
            writer.finish();
        }
        LearningCurvePlan p = plan(QStringLiteral("one-task"));
        p.datasets = {oneTask};
        p.strategies = {QStringLiteral("random"), QStringLiteral("entropy"), QStringLiteral("auto")};
        p.seeds = 2;
        p.maxFraction = 0.5;
        p.roundFraction = 0.1;
        const QJsonObject results = runLearningCurves(p).results;
        const QJsonObject entry = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("one-task")).toObject();
        QVERIFY(entry.value(QStringLiteral("single_task")).toBool());
        const QJsonObject curve = entry.value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                      .value(QStringLiteral("curves")).toObject().value(QStringLiteral("entropy")).toObject()
                                      .value(QStringLiteral("0")).toObject();
        QCOMPARE(curve.value(QStringLiteral("pool")).toInt(), 18); // 60 % of the task's 30 rollouts
        const QJsonObject last = curve.value(QStringLiteral("points")).toArray().last().toObject();
        QVERIFY(last.value(QStringLiteral("seen")).toObject().value(QStringLiteral("timestamp_auroc")).isDouble());
        QVERIFY(last.value(QStringLiteral("unseen")).toObject().value(QStringLiteral("timestamp_auroc")).isNull());
        QCOMPARE(last.value(QStringLiteral("audit")).toInt(), auditCount(kDefaultAuditShare, last.value(QStringLiteral("labels")).toInt()));
        QVERIFY(last.value(QStringLiteral("minutes")).toDouble() > 0.0);
        QFile md(p.outputDir + QStringLiteral("/learning-curves.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        const QByteArray text = md.readAll();
        QVERIFY2(text.contains("n/a (one task)"), text.constData());
        QCOMPARE(results.value(QStringLiteral("default_strategy")).toString(), strategyName(defaultStrategy()));
        // Auto's rounds are the bandit's arms, counted in the summary.
        const QJsonObject arms = entry.value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                     .value(QStringLiteral("summary")).toObject().value(QStringLiteral("auto")).toObject()
                                     .value(QStringLiteral("arms")).toObject();
        double share = 0.0;
        for (auto a = arms.begin(); a != arms.end(); ++a) {
            QVERIFY2(parseStrategy(a.key()) && *parseStrategy(a.key()) != SelectionStrategy::Auto, qPrintable(a.key()));
            share += a.value().toObject().value(QStringLiteral("share")).toDouble();
        }
        QVERIFY(arms.size() >= 2);
        QVERIFY(std::abs(share - 1.0) < 1e-9);
    }

    void statisticsByHand()
    {
        QCOMPARE(signTestPValue(0, 0), 1.0);
        QVERIFY(std::abs(signTestPValue(5, 0) - 0.0625) < 1e-12);  // 2 / 32
        QVERIFY(std::abs(signTestPValue(4, 1) - 0.375) < 1e-12);   // 2 x 6 / 32
        QVERIFY(std::abs(normalisedArea({0, 1, 3}, {0.0, 1.0, 1.0}) - (0.5 + 2.0) / 3.0) < 1e-12);
        QVERIFY(std::isnan(normalisedArea({0, 1}, {0.5, std::nan("")})));
        QCOMPARE(labelsToReach({0, 2, 4}, {0.1, 0.5, 0.9}, 0.5), 2.0);
        QCOMPARE(labelsToReach({0, 2, 4}, {0.1, 0.5, 0.9}, 0.95), -1.0);
        const PairedDifference d = pairedDifference({0.3, 0.3, 0.3}, {0.1, 0.1, 0.1});
        QVERIFY(std::abs(d.low - 0.2) < 1e-12 && std::abs(d.high - 0.2) < 1e-12);
        QVERIFY(std::abs(confidenceHalfWidth({1.0, 3.0}) - 12.706 * std::sqrt(2.0) / std::sqrt(2.0)) < 1e-9);
    }

    void badPlansWriteNothing()
    {
        auto refuses = [&](LearningCurvePlan p, const char *expected) {
            try {
                runLearningCurves(p);
            } catch (const DataError &e) {
                QVERIFY2(e.text().contains(QLatin1String(expected)), qPrintable(e.text()));
                QVERIFY2(!QDir(p.outputDir).exists(), qPrintable(p.outputDir));
                return;
            }
            QFAIL(expected);
        };
        LearningCurvePlan unknown = plan(QStringLiteral("bad1"));
        unknown.strategies = {QStringLiteral("entropy"), QStringLiteral("coin-flip")};
        refuses(unknown, "unknown strategy 'coin-flip'");
        LearningCurvePlan over = plan(QStringLiteral("bad2"));
        over.maxFraction = 1.5;
        refuses(over, "at most 100 %");
        LearningCurvePlan blindAuto = plan(QStringLiteral("bad4"));
        blindAuto.strategies = {QStringLiteral("auto")};
        blindAuto.auditShare = 0.0;
        refuses(blindAuto, "audit share above 0");

        const QString noTruth = outcomesOnlyFile();
        LearningCurvePlan blind = plan(QStringLiteral("bad3"));
        blind.datasets = {noTruth};
        refuses(blind, "gt_t_dev");
    }
    void labelsFromADatabase()
    {
        // The copy without ground truth, with human labels for every trajectory of three tasks
        // (the file's own truth, entered as an annotator would): only those take part.
        const QString noTruth = m_dir.filePath(QStringLiteral("no-truth.h5"));
        QVERIFY(QFile::exists(noTruth)); // written by badPlansWriteNothing
        const QString db = m_dir.filePath(QStringLiteral("labels.db"));
        auto truth = openRolloutDataset(m_file);
        auto blind = openRolloutDataset(noTruth);
        int labeled = 0;
        {
            LabelStore store(db);
            const QString fingerprint = registerRolloutDataset(store, *blind);
            std::vector<Annotation> annotations;
            for (const TrajectoryInfo &t : truth->trajectories()) {
                if (t.taskId > 5)
                    continue;
                Annotation a;
                a.dataset = fingerprint;
                a.trajectory = t.key;
                a.annotator = QStringLiteral("tester");
                a.status = AnnotationStatus::Labeled;
                a.outcome = !t.success ? Outcome::Failure : t.gtTDev >= 0 ? Outcome::Recovered : Outcome::CleanSuccess;
                a.tDev = t.gtTDev;
                a.tRec = t.success ? t.gtTRec : -1;
                annotations.push_back(a);
                ++labeled;
            }
            store.saveAll(annotations, false);
        }
        LearningCurvePlan p = plan(QStringLiteral("from-db"));
        p.datasets = {noTruth};
        p.seeds = 2;
        p.labelDatabase = db;
        const QJsonObject results = runLearningCurves(p).results;
        const QJsonObject entry = results.value(QStringLiteral("datasets")).toObject().value(QStringLiteral("no-truth")).toObject();
        QVERIFY2(entry.value(QStringLiteral("labels")).toString().contains(QStringLiteral("%1 labels").arg(labeled)),
                 qPrintable(entry.value(QStringLiteral("labels")).toString()));
        const QJsonObject cell = entry.value(QStringLiteral("starts")).toObject().value(QStringLiteral("weak")).toObject()
                                     .value(QStringLiteral("curves")).toObject().value(QStringLiteral("random")).toObject()
                                     .value(QStringLiteral("0")).toObject();
        // Only labeled tasks' trajectories: the pool is at most the seen share of 6 tasks x 30.
        QVERIFY(cell.value(QStringLiteral("pool")).toInt() > 0);
        QVERIFY(!cell.value(QStringLiteral("labels_digest")).toString().isEmpty());
        QVERIFY(std::isfinite(area(results, QStringLiteral("random"), QStringLiteral("no-truth"))));

        LearningCurvePlan missing = p;
        missing.labelDatabase = m_dir.filePath(QStringLiteral("nowhere.db"));
        missing.outputDir = m_dir.filePath(QStringLiteral("bad4"));
        try {
            runLearningCurves(missing);
            QFAIL("a missing database must be refused");
        } catch (const DataError &e) {
            QVERIFY(e.text().contains(QLatin1String("no such label database")));
            QVERIFY(!QDir(missing.outputDir).exists());
        }
    }
};

QTEST_GUILESS_MAIN(TestLearningCurve)
#include "tst_learningcurve.moc"
