#include "figurecanvas.h"
#include "figures.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QPixmap>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

using namespace figurecanvas;

constexpr double kStripRowHeight = 150.0;
constexpr double kStripFrameSize = 128.0;
constexpr double kStripCaptionWidth = 300.0;
constexpr double kStripPadding = 12.0;
// Bars fill this fraction of a category; the rest separates the groups.
constexpr double kBarWidth = 0.8;

int stripRows(const ModeBreakdown &b)
{
    return int(std::count_if(b.strips.begin(), b.strips.end(), [](const ModeFrameStrip &s) { return !s.frames.empty(); }));
}

bool validate(const ModeBreakdown &b, QString *error)
{
    if (b.modes.isEmpty() || b.policies.empty())
        return fail(error, QStringLiteral("mode breakdown: no modes or no policies"));
    for (const ModeShares &p : b.policies) {
        if (p.shares.size() != size_t(b.modes.size()))
            return fail(error, QStringLiteral("mode breakdown: policy '%1' has %2 shares for %3 modes")
                                   .arg(p.policy)
                                   .arg(p.shares.size())
                                   .arg(b.modes.size()));
        for (double v : p.shares)
            if (!std::isfinite(v) || v < 0.0 || v > 1.0)
                return fail(error, QStringLiteral("mode breakdown: policy '%1' has a share outside [0, 1]").arg(p.policy));
    }
    for (const ModeFrameStrip &s : b.strips)
        for (const QImage &f : s.frames)
            if (f.isNull())
                return fail(error, QStringLiteral("mode breakdown: strip '%1' has an empty frame").arg(s.caption));
    return true;
}

bool validate(const GroupedBars &g, QString *error)
{
    if (g.groups.isEmpty() || g.series.isEmpty())
        return fail(error, QStringLiteral("delay figure: no groups or no series"));
    if (g.values.size() != size_t(g.series.size()))
        return fail(error, QStringLiteral("delay figure: %1 series names but %2 rows of values").arg(g.series.size()).arg(g.values.size()));
    bool anyFinite = false;
    for (size_t k = 0; k < g.values.size(); ++k) {
        if (g.values[k].size() != size_t(g.groups.size()))
            return fail(error, QStringLiteral("delay figure: series '%1' has %2 values for %3 groups")
                                   .arg(g.series[qsizetype(k)])
                                   .arg(g.values[k].size())
                                   .arg(g.groups.size()));
        for (double v : g.values[k])
            anyFinite |= std::isfinite(v);
    }
    if (!anyFinite)
        return fail(error, QStringLiteral("delay figure: no finite value"));
    return true;
}

QBarSeries *newBarSeries(QChart *chart, QAbstractAxis *x, QAbstractAxis *y)
{
    auto *series = new QBarSeries;
    series->setBarWidth(kBarWidth);
    chart->addSeries(series);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
    return series;
}

QBarSet *newBarSet(const QString &name, int colourIndex)
{
    auto *set = new QBarSet(name);
    const QColor colour = methodColor(colourIndex);
    set->setColor(colour);
    set->setBorderColor(colour.darker(130));
    return set;
}

void addStrip(QGraphicsScene &scene, const ModeFrameStrip &strip, double top, double width)
{
    auto *caption = scene.addText(strip.caption, font(Text::Legend));
    caption->setDefaultTextColor(Qt::black);
    caption->setTextWidth(kStripCaptionWidth - kStripPadding);
    caption->setPos(kStripPadding, top + kStripPadding);
    const double available = width - kStripCaptionWidth - kStripPadding;
    const int fit = std::max(1, int(available / (kStripFrameSize + kStripPadding)));
    for (int i = 0; i < std::min(fit, int(strip.frames.size())); ++i) {
        const QImage scaled = strip.frames[size_t(i)].scaled(int(kStripFrameSize) * kFigurePixelRatio, int(kStripFrameSize) * kFigurePixelRatio,
                                                            Qt::KeepAspectRatio, Qt::SmoothTransformation);
        auto *item = scene.addPixmap(QPixmap::fromImage(scaled));
        // The pixmap holds kFigurePixelRatio pixels per logical pixel, so it stays sharp.
        item->setScale(1.0 / kFigurePixelRatio);
        item->setTransformationMode(Qt::SmoothTransformation);
        item->setPos(kStripCaptionWidth + i * (kStripFrameSize + kStripPadding), top + kStripPadding);
        scene.addRect(item->sceneBoundingRect(), QPen(QColor(0x40, 0x40, 0x40), 1.0));
    }
}

} // namespace

QSize modeBreakdownFigureSize(const ModeBreakdown &breakdown)
{
    const int rows = stripRows(breakdown);
    return {kFigureSize.width(), kFigureSize.height() + (rows > 0 ? int(rows * kStripRowHeight + kStripPadding) : 0)};
}

bool renderModeBreakdownFigure(const ModeBreakdown &breakdown, const QString &pngPath, QString *error)
{
    if (!validate(breakdown, error) || !prepare(error))
        return false;
    QGraphicsScene scene;
    QChart *chart = newChart(breakdown.title);
    auto *x = new QBarCategoryAxis;
    styleAxis(x, QStringLiteral("Policy"));
    double top = 0.0;
    for (const ModeShares &p : breakdown.policies) {
        x->append(p.policy);
        for (double v : p.shares)
            top = std::max(top, v);
    }
    const double yMax = std::clamp(std::ceil((top * 100.0 + 2.0) / 10.0) * 10.0, 10.0, 100.0);
    QValueAxis *y = newValueAxis(QStringLiteral("Share of deviating trajectories (%)"), 0.0, yMax, QStringLiteral("%.0f"),
                                 int(yMax / 10.0) + 1);
    QBarSeries *series = newBarSeries(chart, x, y);
    for (qsizetype m = 0; m < breakdown.modes.size(); ++m) {
        QBarSet *set = newBarSet(breakdown.modes[m], int(m));
        for (const ModeShares &p : breakdown.policies)
            set->append(100.0 * p.shares[size_t(m)]);
        series->append(set);
    }
    styleLegend(chart);
    // The series' own marker shape draws bar sets as empty squares; a filled box reads as the bar.
    chart->legend()->setMarkerShape(QLegend::MarkerShapeRectangle);
    const QSize size = modeBreakdownFigureSize(breakdown);
    layOut(scene, chart, QRectF(QPointF(0, 0), QSizeF(kFigureSize)));
    double rowTop = kFigureSize.height();
    for (const ModeFrameStrip &s : breakdown.strips) {
        if (s.frames.empty())
            continue;
        addStrip(scene, s, rowTop, size.width());
        rowTop += kStripRowHeight;
    }
    return saveScene(scene, QSizeF(size), pngPath, error);
}

bool renderModeDelayFigure(const GroupedBars &bars, const QString &pngPath, QString *error)
{
    if (!validate(bars, error) || !prepare(error))
        return false;
    double lo = 0.0, hi = 0.0;
    for (const auto &row : bars.values)
        for (double v : row)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    // Tenths, with headroom; an alarm before the onset gives a negative delay, so 0 may be inside.
    lo = std::floor((lo - (lo < 0.0 ? 0.02 : 0.0)) * 10.0) / 10.0;
    hi = std::max(lo + 0.1, std::ceil((hi + 0.02) * 10.0) / 10.0);
    QGraphicsScene scene;
    QChart *chart = newChart(bars.title);
    auto *x = new QBarCategoryAxis;
    styleAxis(x, QStringLiteral("Failure mode"));
    x->append(bars.groups);
    const int ticks = std::min(11, int(std::lround((hi - lo) * 10.0)) + 1);
    QValueAxis *y = newValueAxis(bars.valueAxis, lo, hi, QStringLiteral("%.2f"), std::max(2, ticks));
    QBarSeries *series = newBarSeries(chart, x, y);
    for (qsizetype k = 0; k < bars.series.size(); ++k) {
        QBarSet *set = newBarSet(bars.series[k], int(k));
        for (double v : bars.values[size_t(k)])
            set->append(std::isfinite(v) ? v : 0.0);
        series->append(set);
    }
    styleLegend(chart);
    // The series' own marker shape draws bar sets as empty squares; a filled box reads as the bar.
    chart->legend()->setMarkerShape(QLegend::MarkerShapeRectangle);
    layOut(scene, chart, QRectF(QPointF(0, 0), QSizeF(kFigureSize)));
    // A missing value is not a zero delay: mark its slot so the reader does not take it for one.
    const double n = double(bars.series.size());
    for (qsizetype k = 0; k < bars.series.size(); ++k)
        for (qsizetype g = 0; g < bars.groups.size(); ++g) {
            if (std::isfinite(bars.values[size_t(k)][size_t(g)]))
                continue;
            const double cx = double(g) - kBarWidth / 2.0 + (double(k) + 0.5) * kBarWidth / n;
            const QPointF at = chart->mapToPosition(QPointF(cx, std::max(lo, 0.0)), series);
            auto *mark = scene.addText(QStringLiteral("n/a"), font(Text::Tick));
            mark->setDefaultTextColor(methodColor(int(k)).darker(120));
            mark->setRotation(-90.0);
            mark->setPos(at.x() - mark->boundingRect().height() / 2.0, at.y() - 4.0);
        }
    return saveScene(scene, QSizeF(kFigureSize), pngPath, error);
}

} // namespace failurespot
