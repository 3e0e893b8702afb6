#pragma once

#include <QColor>
#include <QPen>

class QPalette;

namespace failurespot::featurecolours {

// The features view's colours. The heatmap's scale is diverging (ColorBrewer RdBu, blue below
// the dataset's mean, red above, near-white at it) because a standardized score has a
// meaningful zero; the lines take hues the score chart below does not use (its blue, orange,
// grey, red and purple), so a PC line is never read as p(t) or the band.

// Values beyond +-limit take the end colours; NaN (a missing value) is neutral grey.
QColor diverging(double value, double limit);

bool isDark(const QPalette &palette);
QPen componentPen(int component, bool dark); // PC1, PC2, PC3, ...
QPen signalPen(bool dark);
QPen playheadPen(bool dark);

} // namespace failurespot::featurecolours
