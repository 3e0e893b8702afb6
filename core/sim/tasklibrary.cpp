#include "tasklibrary.h"

namespace failurespot {

namespace {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;
using Rgb = std::array<unsigned char, 3>;

constexpr double kZ = 0.03; // grasp height of an object standing on the table

SimObject object(const char *name, double x, double y, Rgb rgb, double radius = 0.025, bool box = false)
{
    return SimObject{QString::fromLatin1(name), V3(x, y, kZ), rgb, radius, box, false};
}

SimObject handle(const char *name, double x, double y)
{
    return SimObject{QString::fromLatin1(name), V3(x, y, kZ), Rgb{90, 90, 90}, 0.015, true, true};
}

SimTask make(int id, const char *instruction, double difficulty)
{
    SimTask t;
    t.id = id;
    t.instruction = QString::fromLatin1(instruction);
    t.difficulty = difficulty;
    return t;
}

std::vector<SimTask> build()
{
    const Rgb soup{200, 40, 40}, sauce{220, 90, 30}, cheese{70, 110, 210}, butter{240, 210, 80};
    const Rgb whiteMug{235, 235, 235}, yellowMug{230, 220, 120}, moka{80, 80, 90}, bowl{30, 30, 30};
    const Rgb book{150, 60, 160}, pudding{120, 70, 40};
    std::vector<SimTask> tasks;

    SimTask t = make(0, "put both the alphabet soup and the tomato sauce in the basket", 0.8);
    t.objects = {object("alphabet soup", -0.18, -0.12, soup), object("tomato sauce", -0.05, 0.15, sauce)};
    t.fixtures = {{SimFixture::Basket, V2(0.16, 0.0), V2(0.08, 0.08)}};
    t.stages = {{0, V3(0.14, -0.03, kZ + 0.02)}, {1, V3(0.18, 0.03, kZ + 0.02)}};
    tasks.push_back(t);

    t = make(1, "put both the cream cheese box and the butter in the basket", 0.8);
    t.objects = {object("cream cheese", -0.15, 0.12, cheese, 0.025, true), object("butter", 0.0, -0.16, butter, 0.022, true)};
    t.fixtures = {{SimFixture::Basket, V2(0.15, 0.1), V2(0.08, 0.07)}};
    t.stages = {{0, V3(0.13, 0.08, kZ + 0.02)}, {1, V3(0.17, 0.12, kZ + 0.02)}};
    tasks.push_back(t);

    t = make(2, "turn on the stove and put the moka pot on it", 1.1);
    t.objects = {handle("stove knob", 0.12, -0.18), object("moka pot", -0.16, 0.05, moka, 0.03)};
    t.fixtures = {{SimFixture::Stove, V2(0.12, 0.0), V2(0.08, 0.08)}};
    t.stages = {{0, V3(0.17, -0.18, kZ), 0.04}, {1, V3(0.12, 0.0, kZ + 0.01)}};
    tasks.push_back(t);

    t = make(3, "put the black bowl in the bottom drawer of the cabinet and close it", 1.3);
    t.objects = {object("black bowl", -0.15, -0.1, bowl, 0.03), handle("drawer handle", 0.02, 0.12)};
    t.fixtures = {{SimFixture::Cabinet, V2(0.2, 0.12), V2(0.07, 0.08), 1}};
    t.stages = {{0, V3(0.08, 0.12, kZ)}, {1, V3(0.13, 0.12, kZ), 0.04}};
    tasks.push_back(t);

    t = make(4, "put the white mug on the left plate and put the yellow and white mug on the right plate", 1.1);
    t.objects = {object("white mug", 0.0, -0.15, whiteMug), object("yellow and white mug", 0.05, 0.15, yellowMug)};
    t.fixtures = {{SimFixture::Plate, V2(-0.15, 0.12), V2(0.05, 0.05)}, {SimFixture::Plate, V2(0.17, 0.12), V2(0.05, 0.05)}};
    t.stages = {{0, V3(-0.15, 0.12, kZ + 0.01)}, {1, V3(0.17, 0.12, kZ + 0.01)}};
    tasks.push_back(t);

    t = make(5, "pick up the book and place it in the back compartment of the caddy", 0.6);
    t.objects = {object("book", -0.12, -0.12, book, 0.03, true)};
    t.fixtures = {{SimFixture::Caddy, V2(0.12, 0.1), V2(0.09, 0.05)}};
    t.stages = {{0, V3(0.12, 0.13, kZ + 0.02)}};
    tasks.push_back(t);

    t = make(6, "put the white mug on the plate and put the chocolate pudding to the right of the plate", 1.0);
    t.objects = {object("white mug", -0.17, 0.0, whiteMug), object("chocolate pudding", 0.0, -0.17, pudding, 0.022, true)};
    t.fixtures = {{SimFixture::Plate, V2(0.05, 0.1), V2(0.05, 0.05)}};
    t.stages = {{0, V3(0.05, 0.1, kZ + 0.01)}, {1, V3(0.17, 0.1, kZ)}};
    tasks.push_back(t);

    t = make(7, "put both the alphabet soup and the cream cheese box in the basket", 0.9);
    t.objects = {object("alphabet soup", 0.1, -0.16, soup), object("cream cheese", -0.16, 0.1, cheese, 0.025, true)};
    t.fixtures = {{SimFixture::Basket, V2(-0.12, -0.12), V2(0.08, 0.08)}};
    t.stages = {{0, V3(-0.1, -0.14, kZ + 0.02)}, {1, V3(-0.14, -0.09, kZ + 0.02)}};
    tasks.push_back(t);

    t = make(8, "put both moka pots on the stove", 1.3);
    t.objects = {object("moka pot", -0.16, -0.12, moka, 0.03), object("moka pot", -0.14, 0.14, moka, 0.03)};
    t.fixtures = {{SimFixture::Stove, V2(0.14, 0.0), V2(0.08, 0.12)}};
    t.stages = {{0, V3(0.14, -0.06, kZ + 0.01)}, {1, V3(0.14, 0.06, kZ + 0.01)}};
    tasks.push_back(t);

    // Stacking-like placement: the mug goes inside the microwave, then the door is pushed shut.
    t = make(9, "put the yellow and white mug in the microwave and close it", 1.1);
    t.objects = {object("yellow and white mug", -0.15, -0.05, yellowMug), handle("microwave door", 0.02, -0.15)};
    t.fixtures = {{SimFixture::Microwave, V2(0.16, -0.12), V2(0.08, 0.07), 1}};
    t.stages = {{0, V3(0.16, -0.1, kZ + 0.02)}, {1, V3(0.08, -0.15, kZ), 0.04}};
    tasks.push_back(t);
    return tasks;
}

} // namespace

const std::vector<SimTask> &libero10Tasks()
{
    static const std::vector<SimTask> tasks = build();
    return tasks;
}

} // namespace failurespot
