#include "tabletopenv.h"

#include <algorithm>

namespace failurespot {

TabletopEnv TabletopEnv::start(const SimTask &task)
{
    TabletopEnv env;
    env.task = &task;
    for (const SimObject &o : task.objects)
        env.objects.push_back(o.start);
    return env;
}

void TabletopEnv::step(const Action7 &action)
{
    for (int i = 0; i < 3; ++i) {
        ee[i] += std::clamp(action[i], -kMaxDelta, kMaxDelta);
        rpy[i] = std::clamp(rpy[i] + std::clamp(action[3 + i], -0.3, 0.3), -1.0, 1.0);
    }
    // The workspace is bounded by the table and the arm's reach.
    ee.x() = std::clamp(ee.x(), -0.3, 0.3);
    ee.y() = std::clamp(ee.y(), -0.3, 0.3);
    ee.z() = std::clamp(ee.z(), 0.02, 0.35);
    const bool closing = action[6] > 0;
    opening = std::clamp(opening + (closing ? -0.25 : 0.25), 0.0, 1.0);
    if (held >= 0) {
        if (!closing) {
            held = -1; // released: the object stays where it was put
        } else {
            const bool isHandle = task->objects[size_t(held)].handle;
            objects[size_t(held)] = ee;
            if (isHandle) // handles slide along the table only
                objects[size_t(held)].z() = task->objects[size_t(held)].start.z();
        }
    } else if (closing && opening <= 0.25) {
        for (size_t i = 0; i < objects.size(); ++i) {
            if ((objects[i] - ee).norm() < kGraspTolerance) {
                held = int(i);
                break;
            }
        }
    }
}

void TabletopEnv::release()
{
    if (held < 0)
        return;
    objects[size_t(held)].z() = task->objects[size_t(held)].start.z();
    held = -1;
}

bool TabletopEnv::stageDone(int stage) const
{
    const SimStage &s = task->stages[size_t(stage)];
    const Eigen::Vector3d &p = objects[size_t(s.object)];
    return held != s.object && (p.head<2>() - s.target.head<2>()).norm() < 0.03;
}

bool TabletopEnv::success() const
{
    for (size_t s = 0; s < task->stages.size(); ++s)
        if (!stageDone(int(s)))
            return false;
    return true;
}

} // namespace failurespot
