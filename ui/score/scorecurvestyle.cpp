#include "scorecurvestyle.h"

#include <QPainter>
#include <QPalette>
#include <cmath>

namespace failurespot {

namespace {

QPen pen(const QColor &colour, qreal width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(colour, width, style);
    // Flat caps and bevel joins keep the raster stroker cheap on a thousand-point path.
    p.setCapStyle(Qt::FlatCap);
    p.setJoinStyle(Qt::BevelJoin);
    return p;
}

// Drawn at four times the marker size so it stays smooth when scaled down on high-DPI screens.
QImage markerImage(const QColor &colour, qreal markerSize)
{
    const int side = int(std::ceil(markerSize * 4));
    QImage image(side, side, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawEllipse(QRectF(0, 0, side, side));
    return image;
}

} // namespace

bool ScoreCurveStyle::isDark(const QPalette &palette)
{
    return palette.color(QPalette::Window).lightnessF() < 0.5;
}

ScoreCurveStyle ScoreCurveStyle::forTheme(bool dark, qreal alarmMarkerSize)
{
    // Light curves on the dark theme, saturated dark ones on the light theme; hues are shared so
    // a user switching themes finds each curve in the same colour family.
    const QColor score = dark ? QColor(0x6f, 0xb1, 0xff) : QColor(0x1f, 0x5f, 0xbf);
    const QColor band = dark ? QColor(0xff, 0xb0, 0x5c) : QColor(0xd9, 0x6c, 0x00);
    const QColor pseudo = dark ? QColor(0x9a, 0x9a, 0xa0) : QColor(0x80, 0x80, 0x88);
    const QColor alarm = dark ? QColor(0xff, 0x5c, 0x5c) : QColor(0xd6, 0x27, 0x28);
    const QColor onset = dark ? QColor(0xe0, 0x7b, 0xff) : QColor(0x8e, 0x24, 0xaa);
    const QColor segment = dark ? QColor(255, 90, 90, 60) : QColor(214, 39, 40, 45);
    const QColor playhead = dark ? QColor(0xf0, 0xf0, 0xf0) : QColor(0x20, 0x20, 0x20);

    ScoreCurveStyle style;
    style.score = pen(score, 2.0);
    // One pixel keeps the dashed band on the raster engine's cosmetic fast path; a wider dash
    // goes through the dash stroker and doubled the redraw time of a 1000-point trajectory.
    style.band = pen(band, 1.0, Qt::DashLine);
    style.pseudoLabel = pen(pseudo, 1.0);
    style.onset = pen(onset, 1.5);
    style.playhead = pen(playhead, 1.5);
    style.alarm = alarm;
    style.alarmMarker = markerImage(alarm, alarmMarkerSize);
    style.segment = QBrush(segment);
    return style;
}

} // namespace failurespot
