#include "featurecolours.h"

#include <QPalette>

#include <algorithm>
#include <array>
#include <cmath>

namespace failurespot::featurecolours {

namespace {

// ColorBrewer RdBu, 11 classes, reversed: index 0 is the most negative.
constexpr std::array<QRgb, 11> kRdBu{0x053061, 0x2166ac, 0x4393c3, 0x92c5de, 0xd1e5f0, 0xf7f7f7,
                                     0xfddbc7, 0xf4a582, 0xd6604d, 0xb2182b, 0x67001f};

QPen pen(const QColor &colour, qreal width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(colour, width, style);
    p.setCapStyle(Qt::FlatCap);
    p.setJoinStyle(Qt::RoundJoin);
    return p;
}

} // namespace

QColor diverging(double value, double limit)
{
    if (!std::isfinite(value) || !(limit > 0.0))
        return QColor(0x9a, 0x9a, 0x9a);
    const double position = (std::clamp(value / limit, -1.0, 1.0) + 1.0) / 2.0 * double(kRdBu.size() - 1);
    const auto i = std::min(size_t(position), kRdBu.size() - 2);
    const double f = position - double(i);
    const QColor a(kRdBu[i]), b(kRdBu[i + 1]);
    return QColor::fromRgbF(float(a.redF() + f * (b.redF() - a.redF())), float(a.greenF() + f * (b.greenF() - a.greenF())),
                            float(a.blueF() + f * (b.blueF() - a.blueF())));
}

bool isDark(const QPalette &palette)
{
    return palette.color(QPalette::Window).lightnessF() < 0.5;
}

QPen componentPen(int component, bool dark)
{
    // ColorBrewer Dark2's teal, magenta and mustard (lighter variants on the dark theme).
    static const std::array<QColor, 3> light{QColor(0x1b, 0x9e, 0x77), QColor(0xe7, 0x29, 0x8a), QColor(0xb8, 0x86, 0x0b)};
    static const std::array<QColor, 3> darkColours{QColor(0x4f, 0xd1, 0xa8), QColor(0xff, 0x6e, 0xb4), QColor(0xf2, 0xc2, 0x3a)};
    const auto &colours = dark ? darkColours : light;
    return pen(colours[size_t(std::clamp(component, 0, int(colours.size()) - 1))], 1.6);
}

QPen signalPen(bool dark)
{
    return pen(dark ? QColor(0xc8, 0xc8, 0xd0) : QColor(0x50, 0x50, 0x58), 1.3, Qt::DashLine);
}

QPen playheadPen(bool dark)
{
    // As the score chart's playhead, so the two read as one cursor.
    return pen(dark ? QColor(0xf0, 0xf0, 0xf0) : QColor(0x20, 0x20, 0x20), 1.5);
}

} // namespace failurespot::featurecolours
