#include "outcomeonlyfile.h"
#include "testfiles.h"

#include "active/selection.h"
#include "active/roundmodel.h"
#include "store/annotation.h"
#include "data/dataerror.h"
#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "model/datasetarrays.h"
#include "sim/rolloutsimulator.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <set>

using namespace failurespot;

// The workbench's loop on a small simulated dataset: weak pretraining, fine-tuning on the
// non-audit human labels, the band from audit successes, the queue with its audit places, the
// trajectory-label start where weak supervision has nothing to read, cancel and re-scoring.
class TestRoundModel : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<RolloutDataset> m_dataset;
    std::unique_ptr<DatasetArrays> m_data;
    AuditSet m_audit;

    RoundRequest quick() const
    {
        RoundRequest r;
        r.hidden = 16;
        r.pretrainEpochs = 4;
        r.fineTuneEpochs = 4;
        r.fingerprint = datasetFingerprint(*m_dataset);
        return r;
    }

    HumanLabel truth(int i) const
    {
        const TrajectoryInfo &t = m_dataset->trajectory(i);
        return {i, !t.success, t.gtTDev, t.gtTRec, t.gtMode == QLatin1String("none") ? QString() : t.gtMode, 30.0};
    }

    // Fine-tuning `pre`'s weights on the ground truth of the first `labels` non-audit trajectories.
    RoundRequest fineTuning(const RoundModel &pre, size_t labels) const
    {
        RoundRequest r = quick();
        r.pretrained = pre.pretrained;
        r.randomReference = false;
        for (size_t k = 0; k < labels; ++k)
            r.labels.push_back(truth(m_audit.others[k]));
        return r;
    }

    // The audit labels an annotator would give: every audit member's ground truth.
    std::vector<HumanLabel> auditTruth() const
    {
        std::vector<HumanLabel> labels;
        for (int i : m_audit.members)
            labels.push_back(truth(i));
        return labels;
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
        m_data = std::make_unique<DatasetArrays>(loadDatasetArrays(*m_dataset));
        // A third of 72, so the audit set has successes enough for a band and failures to measure.
        m_audit = makeAuditSet(*m_dataset, datasetFingerprint(*m_dataset), 0.3);
        int successes = 0;
        for (int i : m_audit.members)
            successes += m_dataset->trajectory(i).success;
        QVERIFY2(successes >= 4 && int(m_audit.members.size()) - successes >= 2,
                 qPrintable(QStringLiteral("%1 audit members, %2 successes").arg(m_audit.members.size()).arg(successes)));
    }

    void weakPretrainingScoresEveryTrajectory()
    {
        const RoundModel m = trainRoundModel(*m_data, m_audit, quick());
        QVERIFY(!m.cancelled);
        QCOMPARE(trainingPhaseId(m.phase), QStringLiteral("weak pretraining"));
        QCOMPARE(trainingPhaseId(m.start), QStringLiteral("weak pretraining"));
        QVERIFY(m.startNote.isEmpty());
        QCOMPARE(m.labels, 0);
        QCOMPARE(int(m.scores.size()), m_dataset->size());
        QCOMPARE(m.history.size(), size_t(4));
        for (int i = 0; i < m_dataset->size(); ++i) {
            QCOMPARE(int(m.scores[size_t(i)].size()), m_dataset->trajectory(i).numTimestamps);
            QCOMPARE(int(m.pseudoLabels[size_t(i)].size()), m_dataset->trajectory(i).numTimestamps);
            QCOMPARE(m.uncertainty[size_t(i)], trajectoryUncertainty(m.scores[size_t(i)], SelectionStrategy::Entropy));
        }
        // The band comes from the audit set's recorded successes before anyone labels them.
        QVERIFY2(m.band.has_value(), qPrintable(m.bandNote));
        for (int i = 0; i < m_dataset->size(); ++i)
            QCOMPARE(m.detectedOnset[size_t(i)], m.band->firstAlarm(m.scores[size_t(i)]));
        // No audit labels yet: no estimate, and how many it needs.
        QCOMPARE(m.estimates.members, int(m_audit.members.size()));
        QCOMPARE(m.estimates.labeled, 0);
        QCOMPARE(m.estimates.neededForAuroc, kMinimumAuditLabels);
        QVERIFY(!m.estimates.timestampAuroc.defined());
        // The file's ground truth, over every trajectory (none was fine-tuned on).
        QCOMPARE(m.truth.trajectories, m_dataset->size());
        QVERIFY(m.truth.timestampAuroc > 0.0 && m.truth.timestampAuroc < 1.0);
        QVERIFY(m.stopping.sentence.contains(QStringLiteral("more round")));
    }

    void failuresGetModeSuggestionsAndAPerModeTable()
    {
        const RoundModel m = trainRoundModel(*m_data, m_audit, quick());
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
        RoundRequest r = quick();
        r.pretrained = m.pretrained;
        r.fineTune = false;
        const int failed = m.modes.trajectories.front();
        r.labels.push_back({failed, true, std::max(0, m_dataset->trajectory(failed).gtTDev), -1, QStringLiteral("other")});
        const RoundModel tagged = trainRoundModel(*m_data, m_audit, r);
        QCOMPARE(tagged.suggestedMode[size_t(failed)], QStringLiteral("other"));
    }

    void fineTuningUsesOnlyNonAuditLabels()
    {
        const RoundModel pre = trainRoundModel(*m_data, m_audit, quick());
        RoundRequest r = fineTuning(pre, 6);
        r.labels.push_back(truth(m_audit.members.front())); // measures, never trains
        const RoundModel m = trainRoundModel(*m_data, m_audit, r);
        QCOMPARE(trainingPhaseId(m.phase), QStringLiteral("fine-tuning"));
        QCOMPARE(m.labels, 6);
        QCOMPARE(m.auditLabels, 1);
        QCOMPARE(m.trainingSeconds, 6 * 30.0);
        QCOMPARE(m.auditSeconds, 30.0);
        QVERIFY(m.pretrained.parameters == pre.pretrained.parameters); // reused, not retrained
        QVERIFY(m.detector.parameters != pre.pretrained.parameters);
        // The ground truth is read only where the detector was not fine-tuned.
        QCOMPARE(m.truth.trajectories, m_dataset->size() - 6);
    }

    void anAuditLabelNeverChangesTheDetector()
    {
        const RoundModel pre = trainRoundModel(*m_data, m_audit, quick());
        RoundRequest r = fineTuning(pre, 5);
        const RoundModel without = trainRoundModel(*m_data, m_audit, r);
        // The most extreme label there is: a failure from its first step, on a recorded success.
        int success = -1;
        for (int i : m_audit.members)
            if (m_dataset->trajectory(i).success)
                success = i;
        QVERIFY(success >= 0);
        r.labels.push_back({success, true, 0, -1, {}});
        const RoundModel with = trainRoundModel(*m_data, m_audit, r);
        QVERIFY(with.detector.parameters == without.detector.parameters);
        QCOMPARE(with.labels, without.labels);
        QCOMPARE(with.auditLabels, 1);
        // ... while on a non-audit trajectory the same label does change it.
        r.labels.back().trajectory = m_audit.others[5];
        const RoundModel trained = trainRoundModel(*m_data, m_audit, r);
        QVERIFY(trained.detector.parameters != without.detector.parameters);
    }

    void queueRanksEveryTrajectoryWithItsAuditPlaces()
    {
        const RoundModel pre = trainRoundModel(*m_data, m_audit, quick());
        for (SelectionStrategy strategy : {SelectionStrategy::Entropy, SelectionStrategy::Stratified, SelectionStrategy::Mixed}) {
            RoundRequest r = fineTuning(pre, 4);
            r.strategy = strategy;
            const std::set<int> labeled(m_audit.others.begin(), m_audit.others.begin() + 4);
            const RoundModel m = trainRoundModel(*m_data, m_audit, r);
            const QueueRanking &q = m.ranking;
            QCOMPARE(q.strategy, strategy);
            QCOMPARE(int(q.order.size()), m_dataset->size());
            QCOMPARE(q.budget, selectionBudget(r.budgetFraction, m_dataset->size()));
            QCOMPARE(q.auditPlaces, auditPlaces(m_audit.share, q.budget));
            QVERIFY(q.auditPlaces >= 1);
            // Unlabeled first, the four labeled last; audit rows say so, the others name the strategy.
            int auditInFirstRound = 0;
            std::vector<int> auditOrder;
            for (size_t k = 0; k < q.order.size(); ++k) {
                const int i = q.order[k];
                QCOMPARE(labeled.count(i) > 0, k >= q.order.size() - 4);
                QCOMPARE(q.rank[size_t(i)], int(k) + 1);
                if (m_audit.contains(i)) {
                    QVERIFY(q.explanation[size_t(i)].startsWith(QStringLiteral("audit: drawn at random")));
                    auditOrder.push_back(i);
                    auditInFirstRound += int(k) < q.budget;
                } else if (!labeled.count(i)) {
                    QVERIFY(q.explanation[size_t(i)].startsWith(strategyName(strategy)));
                }
            }
            QCOMPARE(auditInFirstRound, q.auditPlaces);
            QCOMPARE(auditOrder, m_audit.members); // asked in draw order
            if (strategy == SelectionStrategy::Entropy) {
                double previous = 1e9;
                for (int i : q.order)
                    if (!m_audit.contains(i) && !labeled.count(i)) {
                        QVERIFY(m.uncertainty[size_t(i)] <= previous);
                        previous = m.uncertainty[size_t(i)];
                    }
            }
        }
    }

    void entropyPerSecondDividesByThePredictedSeconds()
    {
        RoundRequest r = quick();
        r.strategy = SelectionStrategy::EntropyPerSecond;
        r.cost.fixedSeconds = 10.0;
        r.cost.secondsPerTimestep = 1.0;
        const RoundModel m = trainRoundModel(*m_data, m_audit, r);
        const int first = m.ranking.order.front() == m_audit.members.front() ? m.ranking.order[1] : m.ranking.order.front();
        const double seconds = 10.0 + m_dataset->trajectory(first).numTimestamps;
        QCOMPARE(m.ranking.score[size_t(first)], m.uncertainty[size_t(first)] / seconds);
        QVERIFY2(m.ranking.explanation[size_t(first)].contains(QStringLiteral("%1 predicted seconds").arg(seconds)),
                 qPrintable(m.ranking.explanation[size_t(first)]));
    }

    void randomReferenceIsMeasuredOnTheAuditLabels()
    {
        RoundRequest r = quick();
        for (size_t k = 0; k < 10; ++k)
            r.labels.push_back(truth(m_audit.others[k]));
        // Without audit labels there is nothing to measure random's draws on.
        const RoundModel unmeasured = trainRoundModel(*m_data, m_audit, r);
        QVERIFY(unmeasured.randomReference.points.empty());
        for (const HumanLabel &l : auditTruth())
            r.labels.push_back(l);
        const RoundModel m = trainRoundModel(*m_data, m_audit, r);
        QCOMPARE(m.randomReference.source, QStringLiteral("ground truth"));
        QCOMPARE(m.randomReference.points.size(), size_t(5)); // 2, 4, 6, 8, 10
        QCOMPARE(m.randomReference.points.back().labels, 10);
        for (const RandomReferencePoint &p : m.randomReference.points) {
            QVERIFY(p.timestampAuroc > 0.0 && p.timestampAuroc < 1.0);
            QCOMPARE(p.draws, 3);
            QVERIFY(p.seconds > 0.0); // ground-truth draws cost what the cost model predicts
        }
        QVERIFY(m.estimates.timestampAuroc.defined());
        QCOMPARE(m.estimates.timestampAuroc.n, int(m_audit.members.size()));
        // Deterministic for the seed.
        const RoundModel again = trainRoundModel(*m_data, m_audit, r);
        QCOMPARE(again.randomReference.points.front().timestampAuroc, m.randomReference.points.front().timestampAuroc);
    }

    void autoDrawsArmsThatAReplayReproduces()
    {
        // Four rounds of `auto`, each adding labels, every version recorded as the session does.
        RoundRequest r = quick();
        r.strategy = SelectionStrategy::Auto;
        r.randomReference = false;
        r.labels = auditTruth();
        const RoundModel start = trainRoundModel(*m_data, m_audit, r);
        r.pretrained = start.pretrained;
        std::vector<RecordedVersion> versions;
        std::vector<SelectionStrategy> arms;
        for (int round = 0; round < 4; ++round) {
            r.versions = versions;
            const RoundModel m = trainRoundModel(*m_data, m_audit, r);
            QVERIFY(m.autoArm.has_value());
            QCOMPARE(m.ranking.arm, *m.autoArm);
            QCOMPARE(m.autoReward.has_value(), round > 0); // the previous round added labels
            QVERIFY(!m.banditShares.isEmpty());
            for (int i : m.ranking.order)
                if (!m_audit.contains(i) && !m.ranking.explanation[size_t(i)].startsWith(QStringLiteral("labeled"))) {
                    QVERIFY(m.ranking.explanation[size_t(i)].startsWith(QStringLiteral("auto (this round: %1)").arg(strategyName(*m.autoArm))));
                    break;
                }
            RecordedVersion v;
            v.id = round + 1;
            v.detectorFile = m_dir.filePath(QStringLiteral("auto-%1.fsdet").arg(round));
            m.detector.save(v.detectorFile);
            v.labels = m.labels;
            v.trainingSeconds = m.trainingSeconds;
            v.auditSeconds = m.auditSeconds;
            v.autoArm = m.autoArm;
            v.autoReward = m.autoReward;
            versions.push_back(v);
            arms.push_back(*m.autoArm);
            for (size_t k = 0; k < 4; ++k) // the round's labels, from the queue's top non-audit rows
                for (int i : m.ranking.order)
                    if (!m_audit.contains(i) && std::none_of(r.labels.begin(), r.labels.end(), [&](const HumanLabel &l) { return l.trajectory == i; })) {
                        r.labels.push_back(truth(i));
                        break;
                    }
        }
        // Replaying the recorded versions, as a reopened project does, draws the same arms.
        for (size_t k = 0; k < versions.size(); ++k) {
            const std::vector<RecordedVersion> upTo(versions.begin(), versions.begin() + long(k) + 1);
            const StrategyBandit bandit = replayBandit(upTo);
            QCOMPARE(bandit.arms()[size_t(bandit.choose(autoDraw(r.fingerprint, int(k) + 1)))], arms[k]);
        }
        // A reopened project re-scores its last version and keeps that round's arm.
        RoundRequest loaded = r;
        loaded.scoreOnly = true;
        loaded.current = Detector::load(versions.back().detectorFile);
        loaded.versions = versions;
        const RoundModel reopened = trainRoundModel(*m_data, m_audit, loaded);
        QCOMPARE(reopened.ranking.arm, arms.back());
        // The stopping hint compares with the model two rounds back, on today's audit labels.
        QVERIFY(reopened.versionAuroc.count(versions.back().id) && reopened.versionAuroc.count(versions[1].id));
        QVERIFY2(reopened.stopping.sentence.startsWith(QStringLiteral("The last 2 rounds added")), qPrintable(reopened.stopping.sentence));
    }

    void withoutWeakInputsTheLoopStartsFromTrajectoryLabels()
    {
        std::vector<testing::OutcomeOnlyTrajectory> runs;
        // Enough rows for 30 epochs to learn from (a few hundred Adam steps).
        for (int i = 0; i < 96; ++i)
            runs.push_back({36 + i % 5, i % 3 == 0, i % 3 == 0 ? 10 + i % 4 : -1});
        const auto dataset = openRolloutDataset(testing::writeOutcomeOnlyFile(m_dir.filePath(QStringLiteral("act.h5")), runs));
        const DatasetArrays data = loadDatasetArrays(*dataset, {}, /*requireActionSignals=*/false);
        QVERIFY(!data.hasActionSignals);
        const AuditSet audit = makeAuditSet(*dataset, datasetFingerprint(*dataset), 0.15);
        RoundRequest r = quick();
        r.pretrainEpochs = 30;
        const RoundModel m = trainRoundModel(data, audit, r);
        QCOMPARE(trainingPhaseId(m.phase), QStringLiteral("trajectory labels"));
        QVERIFY(m.startNote.contains(QStringLiteral("recorded outcomes")));
        // The start is the recommended transfer method (TaskProject-MLP), with its projection.
        QCOMPARE(m.pretrained.method, recommendedTrajectoryMethod());
        QVERIFY(m.startNote.contains(recommendedTrajectoryMethod()));
        const TrajectoryMethod recommended = *findTrajectoryMethod(recommendedTrajectoryMethod());
        QCOMPARE(m.pretrained.taskNormalizer.has_value(), recommended.taskNormalization.has_value());
        QCOMPARE(m.pretrained.taskProjection.has_value(), recommended.taskProjection);
        QCOMPARE(int(m.ranking.order.size()), dataset->size());
        for (int i = 0; i < dataset->size(); ++i) {
            QVERIFY(m.ranking.rank[size_t(i)] > 0);
            QCOMPARE(m.pseudoLabels[size_t(i)].size(), Eigen::Index(0)); // no weak labels to draw
        }
        // Trained on the outcomes, it scores failing steps (after t_dev, where the file's fifth
        // feature steps up) above the steps of successes.
        double failing = 0.0, healthy = 0.0;
        int nFailing = 0, nHealthy = 0;
        for (int i = 0; i < dataset->size(); ++i)
            for (int t = 0; t < runs[size_t(i)].length; ++t) {
                const bool after = runs[size_t(i)].failed && t >= runs[size_t(i)].tDev;
                (after ? failing : healthy) += m.scores[size_t(i)][t];
                ++(after ? nFailing : nHealthy);
            }
        QVERIFY2(failing / nFailing > healthy / nHealthy + 0.1, qPrintable(QStringLiteral("%1 vs %2").arg(failing / nFailing).arg(healthy / nHealthy)));
        // Human labels fine-tune it as with a weak start.
        r.pretrained = m.pretrained;
        r.labels.push_back({audit.others.front(), runs[size_t(audit.others.front())].failed, runs[size_t(audit.others.front())].tDev, -1, {}});
        const RoundModel tuned = trainRoundModel(data, audit, r);
        QCOMPARE(trainingPhaseId(tuned.phase), QStringLiteral("fine-tuning"));
        QCOMPARE(tuned.detector.parent, QStringLiteral("trajectory labels"));
        QCOMPARE(tuned.detector.method, m.pretrained.method); // fine-tuning keeps the statistics it maps by
    }

    void withoutOutcomesOrWeakInputsItSaysWhy()
    {
        std::vector<testing::OutcomeOnlyTrajectory> runs(6, {20, false, -1});
        const QString path = m_dir.filePath(QStringLiteral("no-outcomes.h5"));
        testing::writeOutcomeOnlyFile(path, runs);
        for (size_t i = 0; i < runs.size(); ++i)
            testfiles::removeAttribute(path, QStringLiteral("/data/demo_%1").arg(i), QStringLiteral("success"));
        const auto dataset = openRolloutDataset(path);
        QVERIFY(!dataset->trajectory(0).hasSuccess);
        const DatasetArrays data = loadDatasetArrays(*dataset, {}, false);
        const AuditSet audit = makeAuditSet(*dataset, datasetFingerprint(*dataset), 0.15);
        try {
            trainRoundModel(data, audit, quick());
            QFAIL("trained on nothing");
        } catch (const DataError &e) {
            QVERIFY2(e.text().contains(path) && e.field() == QLatin1String("success"), qPrintable(e.text()));
        }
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
        const RoundModel trained = trainRoundModel(*m_data, m_audit, quick());
        RoundRequest r;
        r.scoreOnly = true;
        r.pretrained = trained.pretrained;
        r.current = trained.detector;
        const RoundModel m = trainRoundModel(*m_data, m_audit, r);
        QCOMPARE(trainingPhaseId(m.phase), QStringLiteral("loaded"));
        QVERIFY(m.history.empty());
        for (size_t i = 0; i < m.scores.size(); ++i)
            QVERIFY(m.scores[i] == trained.scores[i]);
    }

    void cancelReturnsPromptly()
    {
        std::atomic<bool> cancel{true};
        const RoundModel m = trainRoundModel(*m_data, m_audit, quick(), {}, &cancel);
        QVERIFY(m.cancelled);
        QVERIFY(m.scores.empty());
        bool stopped = false;
        const RoundModel byCallback = trainRoundModel(*m_data, m_audit, quick(), [&](TrainingPhase, const TrainingProgress &) {
            stopped = true;
            return false;
        });
        QVERIFY(stopped);
        QVERIFY(byCallback.cancelled);
    }
};

QTEST_GUILESS_MAIN(TestRoundModel)
#include "tst_roundmodel.moc"
