#pragma once

#include "tasklibrary.h"

#include <Eigen/Core>

#include <vector>

namespace failurespot {

using Action7 = Eigen::Matrix<double, 7, 1>; // dx, dy, dz, droll, dpitch, dyaw, gripper (+1 close)

// Kinematic tabletop world: the end effector follows the commanded deltas exactly, the gripper
// opens and closes over a few steps, and an object is attached while the closed gripper holds
// it. Copyable and cheap, so the scripted policy can roll it forward to predict a chunk.
struct TabletopEnv
{
    Eigen::Vector3d ee{0.0, 0.0, 0.2};
    Eigen::Vector3d rpy{0.0, 0.0, 0.0};
    double opening = 1.0;           // 1 = fully open, 0 = closed
    int held = -1;
    std::vector<Eigen::Vector3d> objects;
    const SimTask *task = nullptr;

    static TabletopEnv start(const SimTask &task);

    void step(const Action7 &action);
    void release();                 // drops the held object where it is (a slip)
    bool stageDone(int stage) const;
    bool success() const;

    static constexpr double kMaxDelta = 0.05;     // per step; larger commands are clipped
    static constexpr double kGraspTolerance = 0.02;
};

} // namespace failurespot
