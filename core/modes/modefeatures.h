#pragma once

#include "data/trajectory.h"
#include "signals/actionsignals.h"

#include <QStringList>

#include <vector>

namespace failurespot {

// Positions in ModeFeatures::values; modeFeatureNames() names them in the same order.
enum class ModeFeature {
    ConsistencyMean,      // mean c_t over the window
    ConsistencyTrend,     // least-squares slope of c_t, per timestamp
    ExecMagnitudeMean,    // mean r_exec_t
    MagnitudeMean,        // mean r_t
    ExecMagnitudeVar,     // population variance of r_exec_t
    MagnitudeVar,         // population variance of r_t
    GripperToggling,      // sign changes of the gripper per executed env step
    Repetition,           // max over lags 2..6 of the mean cosine of chunk t and chunk t + lag
    PathLength,           // sum of |translation| of the executed actions, per env step
    NetDisplacement,      // |sum of translations|, per env step
    Straightness,         // net displacement / path length, in [0, 1]
};

inline constexpr int kModeFeatureCount = 11;

// Discovery statistics of one failed trajectory after its onset, from the actions alone.
struct ModeFeatures
{
    std::vector<double> values; // kModeFeatureCount entries, never NaN

    double operator[](ModeFeature f) const { return values[size_t(f)]; }
};

// Short names for reports and cluster descriptions ("repetition", "path length", ...).
const QStringList &modeFeatureNames();

// data: chunks T x (H * D), actions N x D with envStep (T entries) mapping a timestamp to its
// first env step; signals: c_t, r_t, r_exec_t, T entries each (computeActionSignals or
// signalsForTrajectory). The window is [onset, T), moved earlier so it holds at least four
// timestamps when the trajectory has them. onset < 0 means unknown: the middle of the
// trajectory is used then, a guess that keeps roughly the failing half of a failure that runs
// to the step limit.
//
// Rates and path statistics are per executed env step, not per timestamp: pi0 executes five
// actions per query and OpenVLA one, so per-timestamp rates would differ five-fold between
// policies for the same motion and pooled clusters would split by policy instead of by mode.
// The gripper is the last action dimension (LIBERO: -1 open, +1 closed); the translation is the
// first three. Without actions (plain chunk files) the first action of each chunk stands in for
// the executed ones. D = 0 or T = 0 gives zeros.
ModeFeatures modeFeatures(const TrajectoryData &data, const ActionSignals &signals, int onset);

} // namespace failurespot
