#pragma once

#include <QString>

#include <optional>

namespace failurespot {

// How a detector's alarm compares with a trajectory's label, for the inspection mode.
enum class DetectionOutcome {
    Unknown,        // no label and no outcome to compare against
    CorrectSilence, // a success (clean or recovered, outside its failure segment) with no alarm
    FalseAlarm,     // an alarm on a clean success, or before t_dev
    MissedFailure,  // a failure (or recovered deviation) with no alarm at all
    EarlyOnset,     // alarm more than `tolerance` timestamps before t_dev (only when t_dev is known)
    LateOnset,      // alarm more than `tolerance` timestamps after t_dev
    OnTime,         // alarm within `tolerance` of t_dev, or any alarm on a failure without t_dev
};

QString detectionOutcomeName(DetectionOutcome outcome); // "missed failure", "false alarm", ...

// failed: the trajectory deviated (a failure, or a recovered success with t_dev); tDev: the
// annotated onset or -1; tau: the first alarm or -1. On a clean success any alarm is a false
// alarm. On a deviation an alarm earlier than t_dev - tolerance is early (a false alarm in the
// paper's timestep sense, but the annotator wants to see it next to the onset).
DetectionOutcome classifyDetection(std::optional<bool> failed, int tDev, int tau, int tolerance);

} // namespace failurespot
