#pragma once

#include "conformal/functionalband.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>

#include <map>
#include <vector>

namespace failurespot {

// One evaluated trajectory: its scores, per-timestep labels and what the metrics need to know.
struct EvaluatedTrajectory
{
    QString key;
    int task = -1;
    bool failed = false;      // trajectory label Y_i
    int tDev = -1;            // annotated onset (timestamp), -1 = none
    Eigen::VectorXf scores;   // p_t, length T_i
    Eigen::VectorXf labels;   // y_t in {0, 1}, length T_i
};

struct AlphaMetrics
{
    double alpha = 0.0;
    double tprTimestep = 0.0, tnrTimestep = 0.0, balancedAccuracy = 0.0;
    double tprTrajectory = 0.0, tnrTrajectory = 0.0;
    double meanDetectedOnset = 0.0;   // mean tau_alpha / T_i over failed trajectories (undetected: 1.0)
    double meanAnnotatedOnset = 0.0;  // mean t_dev / T_i over failed trajectories
};

struct DetectionMetrics
{
    // NaN when undefined (one class only)
    double timestampAuroc = 0.0;
    double timestampAurocEarly = 0.0;   // restricted to t < the task's shortest rollout length
    double trajectoryAuroc = 0.0;       // max p_t over t < task_min_step (SAFE's rule)
    double trajectoryAurocFull = 0.0;   // max p_t over the whole trajectory
    std::vector<AlphaMetrics> perAlpha; // empty without a band
};

// Shortest rollout length per task over `lengthsByTask` (task -> lengths of all its
// rollouts in the whole dataset, not only the evaluated ones).
std::map<int, int> taskMinimumSteps(const std::vector<std::pair<int, int>> &taskAndLength);

// AUROCs over the evaluated trajectories. An AUROC whose items all have one label (every
// timestamp, or every trajectory, failed or all succeeded) is undefined and NaN (null in
// metricsToJson). Throws std::invalid_argument when scores and labels differ in length.
// `bands` are one per alpha (may be empty).
DetectionMetrics evaluateDetection(const std::vector<EvaluatedTrajectory> &trajectories,
                                   const std::map<int, int> &taskMinSteps,
                                   const std::vector<ConformalBand> &bands);

// The alarm metrics at one band.
AlphaMetrics alarmMetrics(const std::vector<EvaluatedTrajectory> &trajectories, const ConformalBand &band);

QJsonObject metricsToJson(const DetectionMetrics &m);

} // namespace failurespot
