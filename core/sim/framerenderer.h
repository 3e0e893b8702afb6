#pragma once

#include "tabletopenv.h"

#include <QString>

#include <cstdint>
#include <optional>

namespace failurespot {

// The simulator's cameras. AgentView is the fixed scene camera every simulated file has;
// Wrist is a wrist-like view: the same scene from a camera that rides on the gripper.
enum class SimCamera { AgentView, Wrist };

// Draws a camera image of the tabletop with cheap imgproc primitives only, so frames cost little
// next to the HDF5 write.
// - AgentView: a top-down view of the whole table where height shows as size (objects and the
//   gripper grow as they rise) and the gripper's two fingers show its opening.
// - Wrist: a top-down view centred just ahead of the end effector that follows it and zooms in
//   as it descends (the visible patch shrinks with the camera's height above the table), with the
//   two fingers fixed at the bottom of the image, their gap the opening. It does not turn with
//   the gripper's yaw. Like the agent view it depends on the world state only, so it is as
//   deterministic per seed as the rest of the simulator.
class FrameRenderer
{
public:
    explicit FrameRenderer(int size, SimCamera camera = SimCamera::AgentView)
        : m_size(size), m_camera(camera)
    {
    }

    int size() const { return m_size; }
    SimCamera camera() const { return m_camera; }
    // Writes size x size x 3 RGB bytes to `rgb`.
    void render(const TabletopEnv &env, std::uint8_t *rgb) const;

    // "agentview" and "wrist": the names `simulate --cameras` takes and the file stores.
    static QString cameraName(SimCamera camera);
    static std::optional<SimCamera> cameraByName(const QString &name);

private:
    int m_size;
    SimCamera m_camera;
};

} // namespace failurespot
