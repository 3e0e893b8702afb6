#include "scriptedpolicy.h"

#include <algorithm>

namespace failurespot {

namespace {

enum Phase { Approach, Descend, Close, Lift, Carry, Lower, Open, Retreat };

constexpr double kRetreatZ = 0.12;

struct Waypoint
{
    Eigen::Vector3d position;
    bool close = false;
};

Waypoint waypoint(const TabletopEnv &env, const PlanState &plan)
{
    const SimStage &stage = env.task->stages[size_t(plan.stage)];
    const SimObject &object = env.task->objects[size_t(stage.object)];
    const Eigen::Vector3d seen = env.objects[size_t(stage.object)]
                                 + Eigen::Vector3d(plan.graspOffset.x(), plan.graspOffset.y(), 0.0);
    const double above = object.handle ? 0.08 : std::max(stage.carryHeight, 0.1);
    switch (plan.phase) {
    case Approach: return {Eigen::Vector3d(seen.x(), seen.y(), above), false};
    case Descend: return {seen, false};
    case Close: return {env.ee, true};
    case Lift: return {Eigen::Vector3d(env.ee.x(), env.ee.y(), stage.carryHeight), true};
    case Carry: return {Eigen::Vector3d(stage.target.x(), stage.target.y(), stage.carryHeight), true};
    case Lower: return {stage.target, true};
    case Open: return {env.ee, false};
    default: return {Eigen::Vector3d(stage.target.x(), stage.target.y(), kRetreatZ), false};
    }
}

} // namespace

Action7 ScriptedPolicy::control(const TabletopEnv &env, PlanState &plan)
{
    Action7 action = Action7::Zero();
    if (plan.done) {
        action[6] = -1.0;
        return action;
    }
    const int object = env.task->stages[size_t(plan.stage)].object;
    const bool reached = (waypoint(env, plan).position - env.ee).norm() < kReached;
    switch (plan.phase) {
    case Close:
    case Open:
        if (--plan.wait <= 0) {
            if (plan.phase == Close && env.held != object) {
                // The grasp missed: back up and try again, as real policies do.
                ++plan.failedGrasps;
                plan.phase = Approach;
            } else {
                ++plan.phase;
            }
        }
        break;
    case Retreat:
        if (reached) {
            plan.phase = Approach;
            if (++plan.stage == int(env.task->stages.size())) {
                plan.stage = int(env.task->stages.size()) - 1;
                plan.done = true;
                action[6] = -1.0;
                return action;
            }
        }
        break;
    default:
        if (reached) {
            ++plan.phase;
            plan.wait = plan.phase == Close ? 5 : 4;
        }
    }
    const Waypoint w = waypoint(env, plan);
    Eigen::Vector3d delta = kGain * (w.position - env.ee);
    if (delta.norm() > kSpeed)
        delta *= kSpeed / delta.norm();
    action.head<3>() = delta;
    action.segment<3>(3) = -0.3 * env.rpy;
    action[6] = w.close ? 1.0 : -1.0;
    return action;
}

std::vector<Action7> ScriptedPolicy::predict(const TabletopEnv &env, const PlanState &plan, int horizon)
{
    TabletopEnv e = env;
    PlanState p = plan;
    std::vector<Action7> chunk;
    chunk.reserve(size_t(horizon));
    for (int h = 0; h < horizon; ++h) {
        chunk.push_back(control(e, p));
        e.step(chunk.back());
    }
    return chunk;
}

} // namespace failurespot
