#pragma once

#include "conformal/functionalband.h"
#include "eval/metrics.h"

#include <QJsonArray>
#include <QString>

#include <vector>

namespace failurespot {

// How a detector does on the deviating trajectories of one failure mode.
struct ModeMetrics
{
    QString mode;
    int count = 0;                      // deviating trajectories of this mode
    double detectionRate = 0.0;         // detected / count
    double medianDelay = 0.0;           // median tau - t_dev (timestamps) over detected ones with t_dev; NaN if none
    double medianDelayNormalised = 0.0; // median (tau - t_dev) / T_i over the same; NaN if none
    double timestampAuroc = 0.0;        // this mode's timestamps and every success's; NaN when a class is missing
    int detected = 0;                   // trajectories with an alarm (band.firstAlarm >= 0)
};

// modes: one per trajectory; "" or "none" marks a success without deviation. A recovered success
// carries its deviation's mode and counts as that mode (its labels say where it deviated). The
// result is sorted by mode name. A negative delay is an alarm before the annotated onset.
std::vector<ModeMetrics> perModeMetrics(const std::vector<EvaluatedTrajectory> &trajectories,
                                        const std::vector<QString> &modes, const ConformalBand &band);

// One object per mode; NaN becomes null.
QJsonArray modeMetricsToJson(const std::vector<ModeMetrics> &metrics);

} // namespace failurespot
