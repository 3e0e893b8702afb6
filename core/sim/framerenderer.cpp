#include "framerenderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

constexpr double kHalfExtent = 0.32; // agent view: metres of table visible either side of the centre

struct Projection
{
    double scale;
    double cx = 0.0, cy = 0.0;        // the table point at the image centre
    double half = kHalfExtent;        // metres visible either side of it
    cv::Point at(double x, double y) const
    {
        // Camera looks down with x to the right and y away from the viewer (up in the image).
        // With cx = cy = 0 this is exactly the agent view's original arithmetic (x - 0.0 == x).
        return {int(std::lround((x - cx + half) * scale)), int(std::lround((half - (y - cy)) * scale))};
    }
    int length(double metres) const { return std::max(1, int(std::lround(metres * scale))); }
};

// The wrist camera rides 6 cm above the fingertips and looks down at a point 4 cm ahead of
// them; the half-width it sees is 0.6 x its height above the table, kept within 5 to 20 cm:
// about 0.31 m across at the start height (0.2 m), 0.1 m when grasping near the table.
Projection wristProjection(const TabletopEnv &env, int size)
{
    const double half = std::clamp(0.6 * (env.ee.z() + 0.06), 0.05, 0.2);
    return {size / (2 * half), env.ee.x(), env.ee.y() + 0.04, half};
}

cv::Scalar rgb(int r, int g, int b) { return cv::Scalar(r, g, b); }

void drawFixture(cv::Mat &img, const Projection &p, const SimFixture &f, const TabletopEnv &env)
{
    const cv::Point lo = p.at(f.center.x() - f.halfSize.x(), f.center.y() + f.halfSize.y());
    const cv::Point hi = p.at(f.center.x() + f.halfSize.x(), f.center.y() - f.halfSize.y());
    const cv::Point c = p.at(f.center.x(), f.center.y());
    switch (f.kind) {
    case SimFixture::Basket:
        cv::rectangle(img, lo, hi, rgb(150, 100, 50), cv::FILLED);
        cv::rectangle(img, lo, hi, rgb(100, 60, 25), std::max(1, p.length(0.008)));
        break;
    case SimFixture::Plate:
        cv::circle(img, c, p.length(f.halfSize.x()), rgb(245, 245, 240), cv::FILLED);
        cv::circle(img, c, p.length(f.halfSize.x() * 0.7), rgb(215, 215, 210), 1);
        break;
    case SimFixture::Stove:
        cv::rectangle(img, lo, hi, rgb(60, 60, 65), cv::FILLED);
        cv::circle(img, c, p.length(0.035), rgb(170, 50, 40), std::max(1, p.length(0.006)));
        break;
    case SimFixture::Caddy:
        cv::rectangle(img, lo, hi, rgb(200, 200, 210), cv::FILLED);
        cv::line(img, p.at(f.center.x() - f.halfSize.x(), f.center.y()),
                 p.at(f.center.x() + f.halfSize.x(), f.center.y()), rgb(120, 120, 130), 2);
        break;
    case SimFixture::Cabinet:
    case SimFixture::Microwave: {
        const bool cabinet = f.kind == SimFixture::Cabinet;
        cv::rectangle(img, lo, hi, cabinet ? rgb(120, 80, 50) : rgb(170, 170, 175), cv::FILLED);
        if (f.handleObject >= 0) {
            // The drawer (or door) spans from the body's edge to wherever its handle is now.
            const Eigen::Vector3d &h = env.objects[size_t(f.handleObject)];
            const double edge = f.center.x() - f.halfSize.x();
            cv::rectangle(img, p.at(std::min(edge, h.x()), h.y() + 0.05), p.at(edge, h.y() - 0.05),
                          cabinet ? rgb(150, 105, 70) : rgb(90, 90, 100), cv::FILLED);
        }
        break;
    }
    }
}

void drawScene(cv::Mat &img, const Projection &p, const TabletopEnv &env)
{
    img.setTo(rgb(185, 150, 110)); // wooden table
    for (const SimFixture &f : env.task->fixtures)
        drawFixture(img, p, f, env);

    // Objects: the held one last so it is drawn over the scenery it is carried across.
    const auto drawObject = [&](size_t i) {
        const SimObject &o = env.task->objects[i];
        const Eigen::Vector3d &pos = env.objects[i];
        const cv::Scalar colour = rgb(o.rgb[0], o.rgb[1], o.rgb[2]);
        const double r = o.radius * (1.0 + 2.0 * (pos.z() - o.start.z()));
        if (o.box || o.handle)
            cv::rectangle(img, p.at(pos.x() - r, pos.y() + r), p.at(pos.x() + r, pos.y() - r), colour, cv::FILLED);
        else
            cv::circle(img, p.at(pos.x(), pos.y()), p.length(r), colour, cv::FILLED);
    };
    for (size_t i = 0; i < env.objects.size(); ++i)
        if (int(i) != env.held)
            drawObject(i);
    if (env.held >= 0)
        drawObject(size_t(env.held));
}

void drawGripper(cv::Mat &img, const Projection &p, const TabletopEnv &env)
{
    // Gripper: a shadow on the table, a palm and two fingers whose gap is the opening.
    const double grow = 1.0 + 2.5 * env.ee.z();
    cv::circle(img, p.at(env.ee.x(), env.ee.y() - 0.3 * env.ee.z()), p.length(0.02), rgb(120, 95, 70), cv::FILLED);
    const double yaw = env.rpy.z();
    const Eigen::Vector2d across(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d along(-across.y(), across.x());
    const double gap = (0.012 + 0.03 * env.opening) * grow;
    const double finger = 0.025 * grow;
    const Eigen::Vector2d c = env.ee.head<2>();
    const auto pt = [&](const Eigen::Vector2d &v) { return p.at(v.x(), v.y()); };
    const int thick = std::max(2, p.length(0.009 * grow));
    cv::line(img, pt(c - across * gap + along * finger), pt(c + across * gap + along * finger), rgb(40, 40, 45), thick);
    for (const double side : {-1.0, 1.0})
        cv::line(img, pt(c + side * across * gap + along * finger), pt(c + side * across * gap - along * finger * 0.6),
                 rgb(230, 230, 60), thick);
}

// The fingers as the wrist camera sees them: fixed in the image, entering from the bottom edge,
// their gap the opening.
void drawWristFingers(cv::Mat &img, const TabletopEnv &env)
{
    const int s = img.rows;
    const int gap = int(std::lround(s * (0.08 + 0.22 * env.opening)));
    const int width = std::max(2, s / 14);
    const int top = int(std::lround(s * 0.72));
    for (const int side : {-1, 1}) {
        const int x = s / 2 + side * gap;
        cv::rectangle(img, cv::Point(x - width / 2, top), cv::Point(x + width / 2, s - 1), rgb(230, 230, 60), cv::FILLED);
        cv::rectangle(img, cv::Point(x - width / 2, top), cv::Point(x + width / 2, s - 1), rgb(40, 40, 45), 1);
    }
}

} // namespace

void FrameRenderer::render(const TabletopEnv &env, std::uint8_t *out) const
{
    cv::Mat img(m_size, m_size, CV_8UC3, out);
    if (m_camera == SimCamera::Wrist) {
        drawScene(img, wristProjection(env, m_size), env);
        drawWristFingers(img, env);
        return;
    }
    const Projection p{m_size / (2 * kHalfExtent)};
    drawScene(img, p, env);
    drawGripper(img, p, env);
}

QString FrameRenderer::cameraName(SimCamera camera)
{
    return camera == SimCamera::Wrist ? QStringLiteral("wrist") : QStringLiteral("agentview");
}

std::optional<SimCamera> FrameRenderer::cameraByName(const QString &name)
{
    for (const SimCamera c : {SimCamera::AgentView, SimCamera::Wrist})
        if (cameraName(c) == name)
            return c;
    return std::nullopt;
}

} // namespace failurespot
