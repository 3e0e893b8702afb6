#pragma once

#include "tabletopenv.h"

#include <vector>

namespace failurespot {

// Where the scripted policy is in its plan: stage of the task, phase of the stage's
// approach-descend-close-lift-carry-lower-open-retreat sequence.
struct PlanState
{
    int stage = 0;
    int phase = 0;
    int wait = 0;
    bool done = false;
    int failedGrasps = 0;
    // A perception error: the policy aims this far from the object (repeated-grasp mode).
    Eigen::Vector2d graspOffset{0.0, 0.0};
};

// The healthy controller all simulated policies share: straight moves toward the phase's
// waypoint with a proportional, speed-limited profile, so consecutive chunks agree.
class ScriptedPolicy
{
public:
    // Advances `plan` for the state `env` (at most one phase change) and returns the action.
    static Action7 control(const TabletopEnv &env, PlanState &plan);
    // H actions predicted by rolling copies of the env and plan forward.
    static std::vector<Action7> predict(const TabletopEnv &env, const PlanState &plan, int horizon);

    static constexpr double kSpeed = 0.009;  // metres per step
    static constexpr double kGain = 0.4;
    static constexpr double kReached = 0.01;
};

} // namespace failurespot
