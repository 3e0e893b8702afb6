#pragma once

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
class RolloutDataset;

// Who does what in the workbench's loop. The queue offers only `pool` trajectories; a quarter
// of the dataset is held out and never trained on: its `validation` half picks the best epoch
// (and is the live metric while training), its `evaluation` half gives the reported AUROCs
// and, through its successes, calibrates the conformal band. Assignment is by a hash of each
// trajectory's key within its recorded outcome, so it is stable across sessions and machines.
struct WorkbenchSplit
{
    std::vector<int> pool, validation, evaluation; // dataset indices, ascending
};
WorkbenchSplit makeWorkbenchSplit(const RolloutDataset &dataset, double heldOutFraction = 0.25);

// One human label in the form the method trains on (dataset index; a recovered success has
// failed = false with both times; a clean success has tDev = -1).
struct HumanLabel
{
    int trajectory = -1;
    bool failed = false;
    int tDev = -1;
    int tRec = -1;
    QString mode;   // failure mode tag, "" = none
};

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

// Pretrains (when the request has no pretrained model) on the pool's weak pseudo-labels,
// fine-tunes on the pool's human labels (when there are any), scores every trajectory,
// calibrates the band and evaluates. Cancelling (the flag or the callback) returns promptly
// with cancelled = true; such a model is not meant to be kept. Throws DataError for data
// that cannot be trained on.
WorkbenchModel trainWorkbenchModel(const ExperimentData &data, const WorkbenchSplit &split,
                                   const WorkbenchTrainingRequest &request, const WorkbenchProgress &progress = {},
                                   const std::atomic<bool> *cancel = nullptr);

} // namespace failurespot
