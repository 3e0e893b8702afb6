#pragma once

#include "experiment/experimentmethods.h"
#include "experiment/paralleljobs.h"
#include "experiment/shardspec.h"

#include "active/annotationcost.h"
#include "active/auditset.h"
#include "eval/auditestimate.h"

#include "data/progress.h"

#include <QJsonObject>
#include <QStringList>

#include <cmath>
#include <vector>

namespace failurespot {

// What one point of a learning curve measures on one evaluation group, the alarm metrics at
// alpha = 0.1 (band on the seen-evaluation successes, as the tables). NaN when undefined.
struct CurveMetrics
{
    double timestampAuroc = std::nan("");
    double trajectoryAuroc = std::nan("");
    double balancedAccuracy = std::nan("");
    // Mean over failed trajectories of (tau_alpha - t_dev) / T, an undetected one counting
    // tau_alpha = T (AlphaMetrics: meanDetectedOnset - meanAnnotatedOnset).
    double detectionDelay = std::nan("");
};

struct CurvePoint
{
    int labels = 0;       // trajectories labeled so far, audit draws included (what the annotator paid for)
    int audit = 0;        // of them, audit draws: revealed, never trained on
    double minutes = 0.0; // the annotator-minutes of those labels under the plan's cost model
    CurveMetrics seen, unseen;
    // The detector's timestamp AUROC estimated from the audit labels alone, with its 95 %
    // interval (a bootstrap over audit trajectories): checked against the held-out seen value.
    Estimate auditEstimate;
    QString arm;                  // the strategy that picked this round's labels (auto: the bandit's draw)
    double reward = std::nan(""); // auto: the bandit's reward for the round
};

// Not a selection strategy: takes the pool's ground-truth failures first (in the pool's order),
// then the rest. The reference that shows the machinery can tell orders apart.
inline const QString kOracleStrategy = QStringLiteral("oracle");

inline constexpr int kDefaultCurveSeeds = 10;

struct LearningCurvePlan
{
    QStringList datasets;             // as ExperimentPlan::datasets
    QStringList strategies;           // strategyNames() and/or kOracleStrategy
    std::vector<FineTuneStart> starts{FineTuneStart::Weak};
    int seeds = kDefaultCurveSeeds;
    // Of the labels so far, this share is drawn at random as audit labels (never trained on;
    // they give the estimates and reward auto), for every strategy alike.
    double auditShare = kDefaultAuditShare;
    // What a label costs: the minutes axis and entropy-per-second (the default model: the
    // simulated annotator's times are not recorded anywhere).
    AnnotationCostModel cost = defaultCostModel();
    double roundFraction = 0.025;     // of the seen-task training trajectories, per round
    double maxFraction = 0.4;         // the last budget
    // Each round fine-tunes the start model on all labels so far (false: the workbench's loop,
    // the default) or continues from the previous round's model (true); docs/method.md has
    // the measured comparison.
    bool warmStart = false;
    QString outputDir;
    // Labels to reveal from a label database (finished human labels, the newest per trajectory)
    // instead of, or besides, the file's ground truth; trajectories with neither are left out.
    QString labelDatabase;
    // Reveal trajectory outcomes instead of timestamp labels (outcomeCurveLabels): the curve of
    // the trajectory-label detector as labels grow, on data without timestamps.
    bool revealOutcomes = false;
    ExperimentOptions options;        // epochs, hidden width, learning rate; seed set per curve
    JobOptions jobs;                  // (dataset, start, seed) groups at a time, threads each
    ShardSpec shard;                  // compute only this shard's curves (the whole by default)
};

// The default strategies of `experiment --table learning-curve`: every strategy, plus the oracle.
QStringList defaultCurveStrategies();

// Scores the seen- and unseen-evaluation trajectories with `detector` and measures them; with
// `audit` trajectories, also the audit estimate of the timestamp AUROC (their ground truth).
CurvePoint evaluateCurvePoint(const DatasetArrays &data, const ExperimentSplit &split, const Detector &detector, int labels,
                              const std::vector<int> &audit = {}, unsigned seed = 0);

// One curve from `start` (its point, 0 labels, is `startPoint`): the rounds of the schedule
// over the split's training trajectories, revealing ground-truth timestamp labels.
std::vector<CurvePoint> runLearningCurve(const DatasetArrays &data, const ExperimentSplit &split, const Detector &start,
                                         const CurvePoint &startPoint, const QString &strategy, const std::vector<int> &schedule,
                                         const LearningCurvePlan &plan, unsigned seed);

} // namespace failurespot
