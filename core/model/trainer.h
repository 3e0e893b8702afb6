#pragma once

#include "detector.h"

#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace failurespot {

// Training data that refers to one stacked feature matrix (held once, never copied whole):
// trajectory i occupies rows [offsets[i], offsets[i+1]).
struct TrainingSet
{
    const RowMatrixXf *features = nullptr; // raw features of every row
    std::vector<int> offsets;              // trajectories + 1
    Eigen::VectorXf targets;               // per row: pseudo-label, timestamp label or outcome
    std::vector<int> failed;               // per trajectory: 1 failed, 0 succeeded
    std::vector<char> labeled;             // per trajectory: contributes to the loss
    // Per trajectory: its task key (taskKey), what a task-normalised detector maps its rows by;
    // empty when the caller has no tasks (then every row uses the pooled statistics).
    std::vector<QString> tasks;

    int trajectories() const { return int(offsets.size()) - 1; }
    QString taskOf(int trajectory) const { return tasks.empty() ? QString() : tasks[size_t(trajectory)]; }
};

struct TrainingOptions
{
    int epochs = 30;
    int batchRows = 512;         // MLP with BCE losses: shuffled timesteps per batch
    int batchTrajectories = 16;  // LSTM and the cumulative loss: whole trajectories per batch
    float learningRate = 1e-3f;  // Adam
    float l2 = 0.0f;             // 0.5 * l2 * ||theta||^2 added to the loss
    float positiveWeight = 1.0f; // class weights on the target y: w = y w+ + (1 - y) w-
    float negativeWeight = 1.0f;
    bool standardize = true;     // z-score features with the training rows' statistics
    // Instead of the pooled z-scoring: map each training trajectory's rows by its own task's
    // statistics (TrainingSet::tasks), the pooled ones as the fallback of a task never seen.
    std::optional<TaskNormalization> taskNormalization;
    // Before the pooled z-scoring: project out the directions that predict the task
    // (TaskProjection, fitted by fitTaskProjection). Not together with taskNormalization.
    bool taskProjection = false;
    // Weights each trajectory's loss by the inverse frequency of its outcome in the training
    // set, as SAFE does for both its detectors. Always on for the cumulative loss (SAFE-MLP);
    // with this set, also for trajectory batches of the BCE losses (SAFE-LSTM).
    bool balanceOutcomes = false;
    unsigned seed = 0;
    // Checked between batches (set from any thread): training stops within one batch.
    const std::atomic<bool> *cancel = nullptr;
};

struct TrainingProgress
{
    int epoch = 0;       // 1-based
    int epochs = 0;
    double loss = 0.0;   // mean training loss of the epoch
    double validation = 0.0; // timestamp AUROC on the validation set, or -loss without one
    bool improved = false;
};

// Return false to stop; training then ends promptly with the best weights so far.
using TrainingCallback = std::function<bool(const TrainingProgress &)>;

struct TrainingResult
{
    Detector detector;   // the best epoch's weights
    int bestEpoch = 0;
    bool cancelled = false;
    std::vector<TrainingProgress> history;
};

// Trains a detector with Adam. With `start`, fine-tunes from its weights and keeps its feature
// statistics (pooled or per task), method and pseudo-label percentiles. Deterministic for a
// given seed.
TrainingResult trainDetector(const DetectorConfig &config, LabelSource source, const TrainingSet &train,
                             const TrainingSet *validation, const TrainingOptions &options,
                             const TrainingCallback &callback = {}, const Detector *start = nullptr);

// Mean and inverse standard deviation of the rows (std floored at 1e-6 so constant features
// do not blow up).
// Only the rows listed in `subset` when given (no copy of them is made).
FeatureScaler fitScaler(const RowMatrixXf &rows, const std::vector<int> *subset = nullptr);

// Per-task statistics of the labeled trajectories of `set` (each under TrainingSet::taskOf),
// finalized. Throws std::invalid_argument for non-finite features.
TaskNormalizer fitTaskNormalizer(const TrainingSet &set, TaskNormalization mode);

// The task projection of the labeled trajectories of `set`, fitted on their early window (the
// first rows up to the shortest labeled rollout of their task, TrainingSet::taskOf, so a long
// failure adds no more rows than a short success). Task keys are ordered numerically when they
// are task ids. Throws std::invalid_argument for non-finite features or no labeled rows.
TaskProjection fitTaskProjection(const TrainingSet &set);

} // namespace failurespot
