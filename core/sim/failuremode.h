#pragma once

#include <QString>

namespace failurespot {

// The deviation the simulator injected into one rollout. The rollout format has no field for
// it yet, so it travels next to the trajectory (SimulatedRollout, SimulationSummary).
enum class FailureMode { None, RepeatedGrasp, Stagnation, Swinging, Drop };

inline constexpr int kFailureModeCount = 5;

inline QString failureModeName(FailureMode mode)
{
    switch (mode) {
    case FailureMode::None: return QStringLiteral("none");
    case FailureMode::RepeatedGrasp: return QStringLiteral("repeated-grasp");
    case FailureMode::Stagnation: return QStringLiteral("stagnation");
    case FailureMode::Swinging: return QStringLiteral("swinging");
    case FailureMode::Drop: return QStringLiteral("drop");
    }
    return QString();
}

} // namespace failurespot
