#pragma once

#include <Eigen/Core>
#include <QString>

#include <array>
#include <vector>

namespace failurespot {

// A movable thing on the table. Drawer handles and stove knobs are objects too: the gripper
// grasps and drags them like anything else, which keeps the environment one simple rule set.
struct SimObject
{
    QString name;
    Eigen::Vector3d start;          // metres; z = height of the grasp point
    std::array<unsigned char, 3> rgb{200, 60, 60};
    double radius = 0.025;
    bool box = false;
    bool handle = false;            // drawn as part of a fixture, not lifted
};

// Static scenery drawn under the objects.
struct SimFixture
{
    enum Kind { Basket, Plate, Cabinet, Stove, Caddy, Microwave };
    Kind kind = Plate;
    Eigen::Vector2d center{0, 0};
    Eigen::Vector2d halfSize{0.05, 0.05};
    int handleObject = -1;          // for Cabinet / Microwave: the object that is its handle
};

// One pick-carry-release step of a task.
struct SimStage
{
    int object = 0;
    Eigen::Vector3d target;         // where the grasp point must end, metres
    double carryHeight = 0.14;      // lift height while carrying; low for sliding a handle
};

struct SimTask
{
    int id = 0;
    QString instruction;
    double difficulty = 1.0;        // relative failure rate; the ten tasks average 1
    std::vector<SimObject> objects;
    std::vector<SimFixture> fixtures;
    std::vector<SimStage> stages;
};

// Ten long-horizon tabletop tasks after LIBERO-10 (same instructions, simplified layouts).
const std::vector<SimTask> &libero10Tasks();

} // namespace failurespot
