#pragma once

#include "tabletopenv.h"

#include <cstdint>

namespace failurespot {

// Draws the agent-view camera image of the tabletop: a top-down view where height shows as
// size (objects and the gripper grow as they rise) and the gripper's two fingers show its
// opening. Cheap imgproc primitives only, so frames cost little next to the HDF5 write.
class FrameRenderer
{
public:
    explicit FrameRenderer(int size) : m_size(size) {}

    int size() const { return m_size; }
    // Writes size x size x 3 RGB bytes to `rgb`.
    void render(const TabletopEnv &env, std::uint8_t *rgb) const;

private:
    int m_size;
};

} // namespace failurespot
