#pragma once

#include "active/auditset.h"
#include "active/knownlabels.h"
#include "conformal/functionalband.h"
#include "eval/auditestimate.h"

#include <Eigen/Core>
#include <QString>

#include <cmath>
#include <optional>
#include <vector>

namespace failurespot {

struct DatasetArrays;

// Audit labels before the Model tab shows a timestamp AUROC: fewer give an interval as wide as
// the scale.
inline constexpr int kMinimumAuditLabels = 5;

// What the audit labels say about the current detector. Audit trajectories are a uniform random
// draw of the queue and never trained on, so these estimate the detector on the queue's
// trajectories without bias (docs/method.md, "The workbench's loop").
struct AuditEstimates
{
    int members = 0;              // trajectories in the audit set
    int labeled = 0;              // of them with a counting label
    Estimate timestampAuroc;      // with a trajectory bootstrap interval; n = labeled audit trajectories
    double trajectoryAuroc = std::nan(""); // max score before the task's shortest rollout vs the label's outcome
    AlarmQuality alarms;          // the band's precision (n = alarms) and recall (n = failures)
    int neededForAuroc = 0;       // more audit labels before the AUROC is shown; 0: it is
    QString note;                 // what is missing besides labels and the band, and why; "" when nothing
};

// The timestamp AUROC of `scores` (dataset order; only labeled audit entries are read) on the
// audit labels; NaN without both classes. Value only: auto's reward, the stopping hint, random's
// reference and the rescored versions compare models on the same labels with it.
double auditAurocValue(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                       const std::vector<Eigen::VectorXf> &scores);

// The band calibrated on the audit set's successes (the human label decides where there is one,
// else the recorded outcome), leaving `excluded` out: the rank quantile, or the linear one when
// there are too few curves for the rank's guarantee; none with fewer than 4.
struct AuditBand
{
    std::optional<ConformalBand> band;
    QString note;
};
AuditBand calibrateOnAuditSuccesses(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                                    const std::vector<Eigen::VectorXf> &scores, double alpha, unsigned seed, int excluded = -1);

// Every estimate. A labeled audit success that calibrated the band is judged by the band
// calibrated without it (leave-one-out), so its own curve never vouches for its silence.
AuditEstimates estimateOnAudit(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                               const std::vector<Eigen::VectorXf> &scores, const std::optional<ConformalBand> &band,
                               double alpha, unsigned seed);

// The file's own per-step ground truth (simulated files, act-so101) over every trajectory the
// detector was not fine-tuned on: shown beside the estimates, labelled as such.
struct TruthEvaluation
{
    double timestampAuroc = std::nan("");
    int trajectories = 0; // 0: the file has no ground truth
};
TruthEvaluation evaluateOnUntrainedTruth(const DatasetArrays &d, const std::vector<char> &trainedOn,
                                         const std::vector<Eigen::VectorXf> &scores);

// The stopping hint: what the last `rounds` rounds gained on the audit labels per labeled hour.
struct StoppingHint
{
    int rounds = 2;
    double gain = std::nan("");    // audit AUROC now minus `rounds` rounds ago, both on today's labels
    double minutes = std::nan(""); // annotator-minutes of the labels added in between (audit ones too)
    double pointsPerHour = std::nan("");
    QString sentence;              // always set: the hint, or what it still needs
};
inline constexpr double kWorthwhilePointsPerHour = 1.0; // below: the hint suggests stopping
// `roundsMissing` > 0: there is no model `rounds` rounds back yet. `auditLabels` is what both
// AUROCs were measured on (said in the sentence: few labels make a noisy difference).
StoppingHint stoppingHint(double aurocNow, double aurocThen, double secondsNow, double secondsThen, int rounds,
                          int roundsMissing, int auditLabels);

} // namespace failurespot
