#pragma once

#include "detectorconfig.h"
#include "loss.h"
#include "tasknormalizer.h"
#include "taskprojection.h"

#include "data/trajectory.h"
#include "signals/weaksupervision.h"

#include <Eigen/Core>
#include <QString>

#include <optional>

namespace failurespot {

// Per-feature z-scoring with training statistics (identity when disabled).
struct FeatureScaler
{
    Eigen::RowVectorXf mean;
    Eigen::RowVectorXf inverseStd;

    bool enabled() const { return mean.size() > 0; }
    void applyTo(Eigen::Ref<RowMatrixXf> rows) const;
};

// The key a trajectory's task has in a detector's task statistics: its task id as text, so the
// same task keeps its key across the files of a folder and in Python (Trajectory.task_id).
QString taskKey(int taskId);

// A trained failure detector: architecture, weights, and everything needed to score new data
// the way it was trained (feature statistics, the pseudo-label normalisation). Value type;
// scoring is const and may run on several threads at once.
struct Detector
{
    DetectorConfig config;
    FeatureScaler scaler;          // pooled z-scoring (after taskProjection); unused when taskNormalizer is set
    // Per-task statistics of h_t (docs/method.md, "Training from trajectory outcomes"): each
    // row is mapped by its task's statistics, a task never observed by the pooled ones. A new
    // task's statistics come from its unlabeled rollouts (OnlineMonitor::observeUnlabeled).
    std::optional<TaskNormalizer> taskNormalizer;
    // The task-predictive directions projected out of h_t before the pooled z-scoring
    // (TaskProject-MLP): the same for every task, so it needs nothing of a new one.
    std::optional<TaskProjection> taskProjection;
    QString method;                // the trajectory method it was trained by (trajectorymethod.h); "" otherwise
    Eigen::VectorXf parameters;
    WeakSupervision weak;          // the pseudo-label percentiles of the pretraining data
    LabelSource trainedOn = LabelSource::Weak;
    QString parent;                // model this one was fine-tuned from (file name), if any
    QString notes;

    bool isValid() const { return parameters.size() > 0; }
    // Throws std::invalid_argument saying why when there are no task statistics to update
    // from unlabeled rollouts (a projected detector needs none: it maps every task alike).
    void requireTaskStatistics() const;

    // Maps raw rows of one task the way training did (the projection if any, then its task's
    // statistics, else the pooled z-scoring). `task` is the trajectory's task key (taskKeyOf);
    // "" uses the pooled statistics.
    void normalise(Eigen::Ref<RowMatrixXf> rows, const QString &task) const;

    // p_t = sigmoid(logit_t) for every row of one trajectory's features (T x F, raw, in time
    // order): what uncertainty-based selection reads. `task` as in normalise().
    Eigen::VectorXf probabilities(const Eigen::Ref<const RowMatrixXf> &features, const QString &task = {}) const;

    // The failure score the band calibrates and alarms compare, per row: p_t, except for a
    // detector trained with the cumulative loss (SAFE-MLP), whose loss trains
    // s_t = sum_{tau<=t} p_tau, so s_t is its score (as in SAFE's code).
    Eigen::VectorXf score(const Eigen::Ref<const RowMatrixXf> &features, const QString &task = {}) const;
    // The same score from probabilities() already computed, for callers that want both
    // without running the network twice.
    Eigen::VectorXf scoreFromProbabilities(Eigen::VectorXf p) const;
    bool scoresCumulatively() const { return trainedOn == LabelSource::Cumulative; }
    // What score() returns, for charts and reports: "p_t" or "s_t = Σ p_τ".
    QString scoreName() const;

    // Versioned binary file with a checksum, written atomically (docs/method.md, "Model file"):
    // version 1 without a method and task statistics, so older builds keep reading such files,
    // version 2 with them, version 3 also with a task projection (so a build that cannot apply
    // the projection refuses the file instead of scoring without it). Throws DataError naming
    // the file and the field.
    void save(const QString &path) const;
    static Detector load(const QString &path);
};

} // namespace failurespot
