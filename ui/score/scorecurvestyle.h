#pragma once

#include <QBrush>
#include <QColor>
#include <QImage>
#include <QPen>

class QPalette;

namespace failurespot {

// Pens and colours of the score panel's curves for the light or the dark chart theme. The panel
// sets them after the theme, because a chart theme repaints every series in its own palette,
// where the band and the alarms could end up the same hue.
struct ScoreCurveStyle
{
    static bool isDark(const QPalette &palette);
    static ScoreCurveStyle forTheme(bool dark, qreal alarmMarkerSize);

    QPen score;
    QPen band;
    QPen pseudoLabel;
    QPen onset;
    QPen playhead;
    QColor alarm;
    QImage alarmMarker;
    QBrush segment;
};

} // namespace failurespot
