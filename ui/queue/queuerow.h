#pragma once

#include "eval/detectionoutcome.h"
#include "store/annotation.h"

#include <QString>

#include <cmath>
#include <optional>

namespace failurespot {

// One trajectory as the queue and the inspection table show it. Plain values gathered by the
// workbench session on the GUI thread.
struct QueueRow
{
    int index = -1;                    // dataset trajectory index (stable identity with key)
    QString key;
    QString task;
    QString policy;
    std::optional<bool> success;       // the rollout's recorded outcome
    int length = 0;                    // T, timestamps
    double uncertainty = std::nan(""); // U_i under the current model; NaN before any model
    int rank = 0;                      // 1-based position under the queue's strategy; 0 = unranked
    QString rankingWhy;                // the strategy's score and its parts, for the tooltip
    bool audit = false;                // drawn at random for the audit: never trained on, measures the detector
    AnnotationStatus status = AnnotationStatus::Unlabeled;
    QString annotator;
    DetectionOutcome detection = DetectionOutcome::Unknown;
    int detectedOnset = -1;            // tau_alpha, -1 = no alarm
    int annotatedOnset = -1;           // t_dev of the label used for the comparison
    QString mode;                      // failure mode of that label (its tag, else the simulator's), "" = none
    QString suggestedMode;             // what discovery suggests for a failure, "" = none
};

} // namespace failurespot
