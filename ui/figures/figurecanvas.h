#pragma once

#include <QColor>
#include <QFont>
#include <QPen>
#include <QSizeF>
#include <QString>

#include <vector>

class QAbstractAxis;
class QAbstractSeries;
class QChart;
class QGraphicsScene;
class QLineSeries;
class QValueAxis;

// Shared look and output path of the paper figures; internal to the figures library.
namespace failurespot::figurecanvas {

// Pixel sizes rather than point sizes: the scene is laid out against the offscreen screen's DPI
// but painted into a QImage with another DPI, and only pixel sizes mean the same on both.
enum class Text { Title, AxisTitle, Tick, Legend, CellValue };
QFont font(Text role);

// Colours picked to stay distinct in print and for common colour-vision deficiencies; blue is
// left out because the paper reserves it for the ground-truth onset line.
QColor methodColor(int index);
inline const QColor kGroundTruthBlue{0x1f, 0x77, 0xb4};
inline const QColor kScoreBlue{0x1f, 0x77, 0xb4};
inline const QColor kDetectRed{0xd6, 0x27, 0x28};

// Sets *error (when given) and returns false, so validation reads as `return fail(...)`.
bool fail(QString *error, const QString &message);
// Makes sure a QApplication exists and that we are on its thread.
bool prepare(QString *error);

// A white chart without animations (they would be captured half-way) and with a paper title.
QChart *newChart(const QString &title);
QValueAxis *newValueAxis(const QString &title, double min, double max, const QString &format,
                         int tickCount);
void styleAxis(QAbstractAxis *axis, const QString &title);
void attach(QChart *chart, QAbstractSeries *series, QAbstractAxis *x, QAbstractAxis *y);
QLineSeries *newVerticalLine(const QString &name, double x, double y0, double y1,
                             const QPen &pen);
// Legend at the bottom in figure fonts, with the marker shape taken from each series.
void styleLegend(QChart *chart);

// Places the chart at `geometry` in the scene and runs its layout now, so plotArea() is valid
// before the caller overlays items on it.
void layOut(QGraphicsScene &scene, QChart *chart, const QRectF &geometry);
// Paints the scene at kFigurePixelRatio and writes the PNG atomically.
bool saveScene(QGraphicsScene &scene, const QSizeF &logicalSize, const QString &pngPath,
               QString *error);

// Strip under the score-curve grid that holds the legend shared by all panels.
inline constexpr int kScoreLegendHeight = 56;

bool allFinite(const std::vector<double> &values);

} // namespace failurespot::figurecanvas
