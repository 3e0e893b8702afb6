#include "memorydataset.h"

#include "experiment/experimentmethods.h"
#include "experiment/experimentsplit.h"
#include "experiment/transferensemble.h"
#include "experiment/transferhead.h"
#include "experiment/transferinputs.h"
#include "experiment/transfermethods.h"
#include "experiment/transferreport.h"
#include "experiment/transfertaskremoval.h"

#include "active/roundjobs.h"
#include "model/trajectorymethod.h"

#include <QJsonArray>
#include <QTest>

#include <random>

using namespace failurespot;

// The transfer candidates (issue 28) on data whose structure is known by construction.
class TestTransfer : public QObject
{
    Q_OBJECT

private:
    // Six tasks, 24 rollouts each (a third fail), 10 steps, 6 features. Every task sits at its own
    // large random offset in every feature (task identity); a failure adds +1.5 to feature 0
    // relative to its task. Only a detector that reads feature 0 against its task's own level
    // transfers to tasks it has not seen.
    static void fillOffsetTasks(MemoryDataset &dataset)
    {
        std::mt19937 rng(3);
        std::normal_distribution<float> normal;
        for (int task = 0; task < 6; ++task) {
            Eigen::RowVectorXf offset(6);
            for (int j = 0; j < 6; ++j)
                offset[j] = 6.0f * normal(rng);
            for (int r = 0; r < 24; ++r) {
                const bool failed = r % 3 == 0;
                RowMatrixXf x(10, 6);
                for (int t = 0; t < 10; ++t)
                    for (int j = 0; j < 6; ++j)
                        x(t, j) = offset[j] + 0.5f * normal(rng) + (failed && j == 0 ? 1.5f : 0.0f);
                dataset.add(task, failed, x, Eigen::VectorXf::Constant(10, 0.1f));
            }
        }
    }

    static QJsonObject lotoCells(const std::map<QString, std::vector<double>> &lotoBySeed)
    {
        QJsonObject byMethod;
        for (const auto &[method, values] : lotoBySeed) {
            QJsonObject bySeed;
            for (size_t s = 0; s < values.size(); ++s)
                bySeed.insert(QString::number(s), QJsonObject{{QStringLiteral("applicable"), true},
                                                              {QStringLiteral("loto_auroc"), std::isnan(values[s]) ? QJsonValue() : QJsonValue(values[s])}});
            byMethod.insert(method, bySeed);
        }
        return byMethod;
    }

private Q_SLOTS:
    void taskNormalisationTransfersAcrossTaskOffsets()
    {
        MemoryDataset dataset;
        fillOffsetTasks(dataset);
        const DatasetArrays data = loadDatasetArrays(dataset);
        const ExperimentSplit split = makeExperimentSplit(dataset, 0);
        QCOMPARE(split.seenTasks.size(), size_t(2));
        ExperimentOptions options;
        options.mlpEpochs = 30;
        const MethodOutput normalised = runMethod(QStringLiteral("TaskNorm-MLP"), data, split, options);
        TrajectoryScores unseen;
        for (int i : split.unseenEval)
            unseen[i] = normalised.scores.at(i);
        const double transfer = windowAuroc(data, unseen);
        QVERIFY2(transfer > 0.9, qPrintable(QString::number(transfer)));
        const double loto = normalised.extra.value(QStringLiteral("loto_auroc")).toDouble(-1);
        QVERIFY2(loto > 0.8 && loto <= 1.0, qPrintable(QString::number(loto)));
        // The same head on rows z-scored by the training rows keeps the offsets and does not
        // transfer (the check that the per-task statistics are what helps).
        const MethodOutput raw = runMethod(QStringLiteral("trajectory labels only (MLP)"), data, split, options);
        TrajectoryScores rawUnseen;
        for (int i : split.unseenEval)
            rawUnseen[i] = raw.scores.at(i);
        QVERIFY2(windowAuroc(data, rawUnseen) < transfer - 0.1, qPrintable(QString::number(windowAuroc(data, rawUnseen))));
    }

    void everyCandidateScoresEveryEvaluatedTrajectory()
    {
        MemoryDataset dataset;
        fillOffsetTasks(dataset);
        const DatasetArrays data = loadDatasetArrays(dataset);
        const ExperimentSplit split = makeExperimentSplit(dataset, 1);
        ExperimentOptions options;
        options.mlpEpochs = 3;
        for (const QString &method : transferCandidates()) {
            const MethodOutput out = runMethod(method, data, split, options);
            QVERIFY2(out.applicable, qPrintable(method));
            QCOMPARE(out.scores.size(), split.seenEval.size() + split.unseenEval.size());
            for (const auto &[i, s] : out.scores) {
                QCOMPARE(s.size(), Eigen::Index(data.rows(i)));
                QVERIFY2(s.allFinite(), qPrintable(method));
            }
            QVERIFY2(out.extra.contains(QStringLiteral("loto_auroc")), qPrintable(method));
        }
    }

    void leaveOneTaskOutNeverScoresATaskItWasFittedOn()
    {
        MemoryDataset dataset;
        fillOffsetTasks(dataset);
        const DatasetArrays data = loadDatasetArrays(dataset);
        const ExperimentSplit split = makeExperimentSplit(dataset, 2);
        int folds = 0;
        const FitAndScore spy = [&](const std::vector<int> &train) -> Scorer {
            ++folds;
            return [&data, train](const std::vector<int> &scored) {
                TrajectoryScores s;
                for (int i : scored) {
                    for (int j : train)
                        if (data.task[size_t(j)] == data.task[size_t(i)])
                            throw std::logic_error("a held-out task was in the fold's training set");
                    s[i] = Eigen::VectorXf::Constant(data.rows(i), float(data.failed[size_t(i)]));
                }
                return s;
            };
        };
        QCOMPARE(leaveOneTaskOutAuroc(spy, data, split.train), 1.0);
        QCOMPARE(folds, int(split.seenTasks.size()));
    }

    void recommendedMethodFollowsThePreRegisteredRule()
    {
        const double nan = std::nan("");
        QJsonObject cells{{QStringLiteral("a"), lotoCells({{QStringLiteral("TaskNorm-MLP"), {0.70, 0.72}},
                                                           {QStringLiteral("Fused-MLP"), {0.80, 0.60}},
                                                           {QStringLiteral("LOTO-MLP"), {0.90, 0.90}},
                                                           {QStringLiteral("SAFE-MLP"), {0.99, 0.99}}})},
                          {QStringLiteral("b"), lotoCells({{QStringLiteral("TaskNorm-MLP"), {0.70, nan}},
                                                           {QStringLiteral("Fused-MLP"), {0.72, 0.70}}})}};
        // LOTO-MLP has no value on b: not eligible; SAFE-MLP is no candidate. TaskNorm-MLP's
        // mean (0.7067) and Fused-MLP's (0.705) tie within 0.5 points: the first listed wins.
        QCOMPARE(recommendedTransferMethod(cells), QStringLiteral("TaskNorm-MLP"));
        QJsonObject results;
        addTransferReport(results, cells, QJsonArray{QStringLiteral("a"), QStringLiteral("b")});
        QCOMPARE(results.value(QStringLiteral("recommended_method")).toString(), QStringLiteral("TaskNorm-MLP"));
        cells.insert(QStringLiteral("b"), lotoCells({{QStringLiteral("Fused-MLP"), {0.90, 0.90}}}));
        QCOMPARE(recommendedTransferMethod(cells), QStringLiteral("Fused-MLP"));
        QVERIFY(recommendedTransferMethod(QJsonObject{}).isEmpty());
    }

    void taskDirectionsSpanTheTaskMeans()
    {
        // Three tasks apart in features 0 and 1 only; 5 features.
        std::mt19937 rng(5);
        std::normal_distribution<float> normal;
        Eigen::MatrixXd rows(90, 5);
        std::vector<int> task;
        for (int r = 0; r < 90; ++r) {
            task.push_back(r % 3);
            for (int j = 0; j < 5; ++j)
                rows(r, j) = normal(rng);
            rows(r, 0) += 4.0 * (r % 3);
            rows(r, 1) -= 3.0 * (r % 3 == 1);
        }
        const Eigen::MatrixXd q = taskPredictiveDirections(rows, task, 2, 8);
        QCOMPARE(q.cols(), Eigen::Index(2));
        QVERIFY((q.transpose() * q - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff() < 1e-9);
        // The removed span holds (nearly all of) features 0 and 1.
        QVERIFY2(q.topRows(2).squaredNorm() > 1.8, qPrintable(QString::number(q.topRows(2).squaredNorm())));
    }

    void ridgePrimalAndDualAgree()
    {
        std::mt19937 rng(9);
        std::normal_distribution<double> normal;
        for (const auto &[rows, cols] : {std::pair{40, 6}, std::pair{6, 40}}) {
            Eigen::MatrixXd x(rows, cols), y(rows, 2);
            for (Eigen::Index i = 0; i < x.size(); ++i)
                x.data()[i] = normal(rng);
            for (Eigen::Index i = 0; i < y.size(); ++i)
                y.data()[i] = normal(rng);
            // The primal solution written out, against whichever form ridgeWeights picks.
            Eigen::MatrixXd gram = x.transpose() * x;
            gram.diagonal().array() += 0.5;
            const Eigen::MatrixXd primal = gram.ldlt().solve(x.transpose() * y);
            QVERIFY((ridgeWeights(x, y, 0.5) - primal).cwiseAbs().maxCoeff() < 1e-9);
        }
    }

    void productTrainsTaskProjectMlpAsTheExperiment()
    {
        // Four tasks whose ids sort differently as text ("10" < "2"), rollouts of 8 to 12 steps
        // (so the early window is shorter than most), 16 features with task offsets.
        MemoryDataset dataset;
        std::mt19937 rng(11);
        std::normal_distribution<float> normal;
        for (int task : {2, 9, 10, 11}) {
            Eigen::RowVectorXf offset(16);
            for (int j = 0; j < 16; ++j)
                offset[j] = 3.0f * normal(rng);
            for (int r = 0; r < 12; ++r) {
                const bool failed = r % 3 == 0;
                RowMatrixXf x(8 + (r * 7 + task) % 5, 16);
                for (int t = 0; t < x.rows(); ++t)
                    for (int j = 0; j < 16; ++j)
                        x(t, j) = offset[j] + normal(rng) + (failed && j < 2 && t >= 4 ? 1.5f : 0.0f);
                dataset.add(task, failed, x, Eigen::VectorXf::Constant(x.rows(), 0.1f));
            }
        }
        const DatasetArrays data = loadDatasetArrays(dataset);
        const std::vector<int> all = allTrajectories(data);
        ExperimentOptions options;
        options.mlpEpochs = 4;
        options.seed = 3;
        const TrajectoryScores experiment = taskProjectedCandidate(data, options)(all)(all);

        // The product: the default of `train --labels trajectory` and the workbench's
        // outcome-only start, with the experiment head's epochs and seed.
        QCOMPARE(recommendedTrajectoryMethod(), QStringLiteral("TaskProject-MLP"));
        QVERIFY(transferCandidates().contains(recommendedTrajectoryMethod()));
        TrainingOptions training;
        training.epochs = options.mlpEpochs;
        training.learningRate = options.learningRate;
        training.seed = options.seed * 1000u + 47u;
        const Detector product = trainOnTrajectoryLabels(data, all, recommendedTrajectoryMethod(), DetectorConfig(), training, {}).detector;
        QVERIFY(product.taskProjection);
        QCOMPARE(product.taskProjection->removedDirections(), 4); // F / 4
        const TaskProjection fitted = fitEarlyWindowProjection(data, all);
        QCOMPARE(product.taskProjection->directions(), fitted.directions());
        QCOMPARE(product.taskProjection->scale(), fitted.scale());
        for (int i : all) {
            const RowMatrixXf rows = data.features.rows.middleRows(data.features.offsets[size_t(i)], data.rows(i));
            QCOMPARE(product.probabilities(rows, data.taskKeyOf(i)), experiment.at(i)); // the same floats
        }
    }

    void summariesAreCausalAndQuantilesAreShares()
    {
        MemoryDataset dataset;
        Eigen::VectorXf mse(4);
        mse << 0.3f, 0.1f, 0.5f, 0.2f;
        dataset.add(0, false, RowMatrixXf::Zero(4, 2), mse);
        dataset.add(1, true, RowMatrixXf::Zero(4, 2), mse);
        const DatasetArrays data = loadDatasetArrays(dataset);
        const RowMatrixXf s = actionSummaries(data);
        QCOMPARE(s.rows(), Eigen::Index(8));
        QCOMPARE(s.cols(), Eigen::Index(9));
        const Eigen::VectorXf &c = data.signals[0].consistency;
        for (int t = 0; t < 4; ++t) {
            QCOMPARE(s(t, 0), c[t]);
            QVERIFY(std::abs(s(t, 3) - c.head(t + 1).mean()) < 1e-6f);
            QCOMPARE(s(t, 6), c.head(t + 1).maxCoeff());
        }
        Eigen::VectorXf v(3);
        v << -1.0f, 2.0f, 10.0f;
        const Eigen::VectorXf q = empiricalQuantiles({0.0f, 1.0f, 2.0f, 3.0f}, v);
        QCOMPARE(q[0], 0.0f);
        QCOMPARE(q[1], 0.75f);
        QCOMPARE(q[2], 1.0f);
    }
};

QTEST_GUILESS_MAIN(TestTransfer)
#include "tst_transfer.moc"
