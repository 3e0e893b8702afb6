#pragma once

#include "active/queueranking.h"
#include "active/randomreference.h"
#include "active/workbenchsplit.h"
#include "active/selection.h"
#include "conformal/functionalband.h"
#include "modes/modediscovery.h"
#include "modes/permodemetrics.h"
#include "model/detector.h"
#include "model/trainer.h"

#include <Eigen/Core>
#include <QString>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace failurespot {

struct ExperimentData;

struct WorkbenchTrainingRequest
{
    DetectorKind kind = DetectorKind::Mlp;
    int hidden = 256;
    std::optional<Detector> pretrained; // the weak-pretrained model; none: pretrain first
    QString pretrainedFile;             // where `pretrained` is saved, if it is (passed through)
    std::optional<Detector> current;    // with scoreOnly: the model to score (a saved version)
    bool scoreOnly = false;
    bool fineTune = true;               // false: stop after weak pretraining even with labels
    std::vector<HumanLabel> labels;     // every human label so far; pool ones train, held-out ones evaluate
    int pretrainEpochs = 0;             // 0: 30 for the MLP, 12 for the LSTM (the experiments' defaults)
    int fineTuneEpochs = 30;
    float learningRate = 1e-3f;
    unsigned seed = 0;
    double alpha = 0.1;
    SelectionStrategy strategy = defaultStrategy(); // the queue's order
    double budgetFraction = 0.15;                   // the round's share of the pool (mixed reads it)
    // Also compute random's expected curve for the Model tab (a few extra fine-tunings) when
    // there are labels and something to evaluate on.
    bool randomReference = true;
};

// What the workbench shows once a model exists. Per-trajectory vectors are in dataset order.
struct WorkbenchModel
{
    Detector pretrained;                 // weak pretraining (the start of every fine-tuning)
    Detector detector;                   // the model scores come from
    QString phase;                       // "weak pretraining", "fine-tuning" or "loaded"
    int labels = 0;                      // pool labels the detector was fine-tuned on
    std::vector<Eigen::VectorXf> scores; // Detector::score: p_t (s_t for a cumulative detector)
    std::vector<Eigen::VectorXf> pseudoLabels;
    std::vector<double> uncertainty;     // U_i, mean binary entropy
    QueueRanking ranking;                // the queue's order under request.strategy, with reasons
    RandomReference randomReference;     // random's expected curve; empty when not computed
    std::vector<int> detectedOnset;      // tau_alpha, -1 = no alarm or no band
    std::optional<ConformalBand> band;   // none with fewer than 4 held-out successes
    QString bandNote;                    // which trajectories calibrated it, or why there is none
    double timestampAuroc = 0.0, trajectoryAuroc = 0.0; // NaN when the evaluation half lacks a class
    int evaluated = 0;                   // evaluation trajectories with labels
    QString evaluationSource;            // "human labels", "ground truth", "human labels and ground truth", "recorded outcomes"
    // Failure modes: a suggestion per trajectory ("" for trajectories not clustered), the
    // clustering behind it, and how the detector does per mode on what it was not trained on.
    std::vector<QString> suggestedMode;
    ModeDiscovery modes;
    std::vector<ModeMetrics> perMode;
    QString perModeNote;
    std::vector<TrainingProgress> history;
    bool cancelled = false;
    // Where the caller saved the detectors, when it did (the workbench does it on its worker
    // thread so the GUI thread never waits for the files).
    QString detectorFile, pretrainedFile;
};

// phase is "loading", "weak pretraining", "fine-tuning" or "scoring"; return false to stop.
using WorkbenchProgress = std::function<bool(const QString &phase, const TrainingProgress &progress)>;

// The loop's jobs (workbenchjobs.h) in order: pretrains (when the request has no pretrained model) on the pool's weak pseudo-labels,
// fine-tunes on the pool's human labels (when there are any), scores every trajectory, ranks
// the queue, calibrates the band, evaluates, analyses the failure modes and computes random's
// reference curve. Cancelling (the flag or the callback) returns promptly
// with cancelled = true; such a model is not meant to be kept. Throws DataError for data
// that cannot be trained on.
WorkbenchModel trainWorkbenchModel(const ExperimentData &data, const WorkbenchSplit &split,
                                   const WorkbenchTrainingRequest &request, const WorkbenchProgress &progress = {},
                                   const std::atomic<bool> *cancel = nullptr);

} // namespace failurespot
