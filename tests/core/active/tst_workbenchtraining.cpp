#include "active/selection.h"
#include "active/workbenchtraining.h"
#include "store/annotation.h"
#include "data/rolloutdataset.h"
#include "model/experimentdata.h"
#include "sim/rolloutsimulator.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <set>

using namespace failurespot;

// The workbench's loop on a small simulated dataset: who is held out, weak pretraining,
// fine-tuning on human labels, the band from held-out successes, cancel and re-scoring.
class TestWorkbenchTraining : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<RolloutDataset> m_dataset;
    std::unique_ptr<ExperimentData> m_data;
    WorkbenchSplit m_split;

    WorkbenchTrainingRequest quick() const
    {
        WorkbenchTrainingRequest r;
        r.hidden = 16;
        r.pretrainEpochs = 4;
        r.fineTuneEpochs = 4;
        return r;
    }

    HumanLabel truth(int i) const
    {
        const TrajectoryInfo &t = m_dataset->trajectory(i);
        return {i, !t.success, t.gtTDev, t.gtTRec, t.gtMode == QLatin1String("none") ? QString() : t.gtMode};
    }

private Q_SLOTS:
    void initTestCase()
    {
        SimulationOptions o;
        o.tasks = 3;
        o.rolloutsPerTask = 24;
        o.featureDim = 16;
        o.frameSize = 0;
        const QString path = m_dir.filePath(QStringLiteral("sim.h5"));
        RolloutSimulator(o).write(path);
        m_dataset = openRolloutDataset(path);
        m_data = std::make_unique<ExperimentData>(loadExperimentData(*m_dataset));
        m_split = makeWorkbenchSplit(*m_dataset);
    }

    void splitIsDisjointStableAndStratified()
    {
        std::set<int> seen;
        for (const auto *part : {&m_split.pool, &m_split.validation, &m_split.evaluation})
            for (int i : *part)
                QVERIFY2(seen.insert(i).second, "a trajectory is in two parts");
        QCOMPARE(int(seen.size()), m_dataset->size());
        const double held = double(m_split.validation.size() + m_split.evaluation.size()) / m_dataset->size();
        QVERIFY2(held > 0.2 && held < 0.3, qPrintable(QString::number(held)));
        const WorkbenchSplit again = makeWorkbenchSplit(*m_dataset);
        QCOMPARE(again.pool, m_split.pool);
        QCOMPARE(again.evaluation, m_split.evaluation);
        int successes = 0, failures = 0;
        for (int i : m_split.evaluation)
            (m_dataset->trajectory(i).success ? successes : failures)++;
        QVERIFY(successes >= 4);
        QVERIFY(failures >= 1);
    }

    void weakPretrainingScoresEveryTrajectory()
    {
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, quick());
        QVERIFY(!m.cancelled);
        QCOMPARE(m.phase, QStringLiteral("weak pretraining"));
        QCOMPARE(m.labels, 0);
        QCOMPARE(int(m.scores.size()), m_dataset->size());
        QCOMPARE(m.history.size(), size_t(4));
        for (int i = 0; i < m_dataset->size(); ++i) {
            QCOMPARE(int(m.scores[size_t(i)].size()), m_dataset->trajectory(i).numTimestamps);
            QCOMPARE(m.uncertainty[size_t(i)], trajectoryUncertainty(m.scores[size_t(i)], SelectionStrategy::Entropy));
        }
        QVERIFY(m.band.has_value());
        for (int i = 0; i < m_dataset->size(); ++i)
            QCOMPARE(m.detectedOnset[size_t(i)], m.band->firstAlarm(m.scores[size_t(i)]));
        // Evaluated on the held-out half against the simulator's ground truth.
        QCOMPARE(m.evaluationSource, QStringLiteral("ground truth"));
        QCOMPARE(m.evaluated, int(m_split.evaluation.size()));
        QVERIFY(m.timestampAuroc >= 0.0 && m.timestampAuroc <= 1.0);
    }

    void failuresGetModeSuggestionsAndAPerModeTable()
    {
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, quick());
        QCOMPARE(int(m.suggestedMode.size()), m_dataset->size());
        for (int i = 0; i < m_dataset->size(); ++i) {
            const bool failed = !m_dataset->trajectory(i).success;
            QCOMPARE(!m.suggestedMode[size_t(i)].isEmpty(), failed); // every failure, nothing else
            if (failed)
                QVERIFY(failureModeNames().contains(m.suggestedMode[size_t(i)]));
        }
        QVERIFY(!m.perMode.empty());
        int counted = 0;
        for (const ModeMetrics &mm : m.perMode)
            counted += mm.count;
        int deviating = 0; // every trajectory deviates or not by the simulator's ground truth
        for (const TrajectoryInfo &t : m_dataset->trajectories())
            deviating += t.gtTDev >= 0;
        QCOMPARE(counted, deviating);
        // A tag on a failure wins over the cluster's name for the members of its cluster.
        WorkbenchTrainingRequest r = quick();
        r.pretrained = m.pretrained;
        r.fineTune = false;
        const int failed = m.modes.trajectories.front();
        r.labels.push_back({failed, true, std::max(0, m_dataset->trajectory(failed).gtTDev), -1, QStringLiteral("other")});
        const WorkbenchModel tagged = trainWorkbenchModel(*m_data, m_split, r);
        QCOMPARE(tagged.suggestedMode[size_t(failed)], QStringLiteral("other"));
    }

    void fineTuningUsesOnlyPoolLabels()
    {
        const WorkbenchModel pre = trainWorkbenchModel(*m_data, m_split, quick());
        WorkbenchTrainingRequest r = quick();
        r.pretrained = pre.pretrained;
        for (size_t k = 0; k < 6; ++k)
            r.labels.push_back(truth(m_split.pool[k]));
        r.labels.push_back(truth(m_split.evaluation.front())); // evaluates, never trains
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, r);
        QCOMPARE(m.phase, QStringLiteral("fine-tuning"));
        QCOMPARE(m.labels, 6);
        QVERIFY(m.pretrained.parameters == pre.pretrained.parameters); // reused, not retrained
        QVERIFY(m.detector.parameters != pre.pretrained.parameters);
        QCOMPARE(m.evaluationSource, QStringLiteral("human labels and ground truth"));
    }

    void queueFollowsTheStrategyAndExplainsItself()
    {
        const WorkbenchModel pre = trainWorkbenchModel(*m_data, m_split, quick());
        for (SelectionStrategy strategy : {SelectionStrategy::Entropy, SelectionStrategy::Stratified, SelectionStrategy::Mixed}) {
            WorkbenchTrainingRequest r = quick();
            r.pretrained = pre.pretrained;
            r.strategy = strategy;
            r.randomReference = false;
            for (size_t k = 0; k < 4; ++k)
                r.labels.push_back(truth(m_split.pool[k]));
            const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, r);
            QCOMPARE(m.ranking.strategy, strategy);
            QCOMPARE(m.ranking.order.size(), m_split.pool.size());
            // Unlabeled first, the four labeled last; every pool row explained, held-out ones unranked.
            for (size_t k = 0; k < m.ranking.order.size(); ++k) {
                const int i = m.ranking.order[k];
                const bool labeled = std::find(m_split.pool.begin(), m_split.pool.begin() + 4, i) != m_split.pool.begin() + 4;
                QCOMPARE(labeled, k >= m.ranking.order.size() - 4);
                QCOMPARE(m.ranking.rank[size_t(i)], int(k) + 1);
                QVERIFY(labeled || m.ranking.explanation[size_t(i)].startsWith(strategyName(strategy)));
            }
            for (int i : m_split.evaluation)
                QCOMPARE(m.ranking.rank[size_t(i)], 0);
            if (strategy == SelectionStrategy::Entropy)
                for (size_t k = 1; k < m.ranking.order.size() - 4; ++k)
                    QVERIFY(m.uncertainty[size_t(m.ranking.order[k])] <= m.uncertainty[size_t(m.ranking.order[k - 1])]);
        }
    }

    void randomReferenceFromTheGroundTruth()
    {
        WorkbenchTrainingRequest r = quick();
        for (size_t k = 0; k < 10; ++k)
            r.labels.push_back(truth(m_split.pool[k]));
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, r);
        QCOMPARE(m.randomReference.source, QStringLiteral("ground truth"));
        QCOMPARE(m.randomReference.points.size(), size_t(5)); // 2, 4, 6, 8, 10
        QCOMPARE(m.randomReference.points.back().labels, 10);
        for (const RandomReferencePoint &p : m.randomReference.points) {
            QVERIFY(p.timestampAuroc > 0.0 && p.timestampAuroc < 1.0);
            QCOMPARE(p.draws, 3);
        }
        // Deterministic for the seed.
        const WorkbenchModel again = trainWorkbenchModel(*m_data, m_split, r);
        QCOMPARE(again.randomReference.points.front().timestampAuroc, m.randomReference.points.front().timestampAuroc);
    }

    void modesFromLoadedActionsEqualModesFromTheFile()
    {
        ModeDiscoveryInput input;
        input.signals = &m_data->signals;
        for (int i = 0; i < m_dataset->size(); ++i) {
            input.deviated.push_back(m_data->failed[size_t(i)]);
            input.onset.push_back(m_data->tDev[size_t(i)]);
            input.tag.push_back(QString());
        }
        const ModeDiscovery fromFile = discoverModes(*m_dataset, input);
        input.actions = &m_data->actions;
        const ModeDiscovery loaded = discoverModes(*m_dataset, input);
        QVERIFY(!fromFile.trajectories.empty());
        QCOMPARE(loaded.trajectories, fromFile.trajectories);
        QCOMPARE(loaded.clustering.assignment, fromFile.clustering.assignment);
        QCOMPARE(loaded.suggestionByTrajectory, fromFile.suggestionByTrajectory);
    }

    void scoreOnlyReproducesTheSavedModel()
    {
        const WorkbenchModel trained = trainWorkbenchModel(*m_data, m_split, quick());
        WorkbenchTrainingRequest r;
        r.scoreOnly = true;
        r.pretrained = trained.pretrained;
        r.current = trained.detector;
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, r);
        QCOMPARE(m.phase, QStringLiteral("loaded"));
        QVERIFY(m.history.empty());
        for (size_t i = 0; i < m.scores.size(); ++i)
            QVERIFY(m.scores[i] == trained.scores[i]);
    }

    void cancelReturnsPromptly()
    {
        std::atomic<bool> cancel{true};
        const WorkbenchModel m = trainWorkbenchModel(*m_data, m_split, quick(), {}, &cancel);
        QVERIFY(m.cancelled);
        QVERIFY(m.scores.empty());
        bool stopped = false;
        const WorkbenchModel byCallback = trainWorkbenchModel(*m_data, m_split, quick(), [&](const QString &, const TrainingProgress &) {
            stopped = true;
            return false;
        });
        QVERIFY(stopped);
        QVERIFY(byCallback.cancelled);
    }
};

QTEST_GUILESS_MAIN(TestWorkbenchTraining)
#include "tst_workbenchtraining.moc"
