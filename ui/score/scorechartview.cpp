#include "scorechartview.h"

#include <QMouseEvent>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// One wheel notch (120 units) zooms by this factor; pixel-precise touchpads send fractions.
constexpr double ZoomPerNotch = 0.8;
// One wheel notch pans by this fraction of the visible span.
constexpr double PanPerNotch = 0.1;

} // namespace

ScoreChartView::ScoreChartView(QChart *chart, QValueAxis *timeAxis, QWidget *parent)
    : QChartView(chart, parent)
    , m_timeAxis(timeAxis)
{
    setRubberBand(QChartView::NoRubberBand);
    setDragMode(QGraphicsView::NoDrag);
    setRenderHint(QPainter::Antialiasing, true);
    viewport()->setCursor(Qt::CrossCursor);
}

void ScoreChartView::setLength(int length)
{
    m_length = std::max(0, length);
    m_dragging = false;
}

double ScoreChartView::fullSpan() const
{
    // A one-sample trajectory still needs a non-empty axis range.
    return std::max(1.0, double(m_length - 1));
}

void ScoreChartView::setVisibleRange(double from, double to)
{
    if (m_length <= 0)
        return;
    if (to < from)
        std::swap(from, to);
    const double full = fullSpan();
    const double span = std::clamp(to - from, std::min(MinimumSpan, full), full);
    const double centre = (from + to) / 2.0;
    const double start = std::clamp(centre - span / 2.0, 0.0, full - span);
    const auto old = visibleRange();
    if (old.first == start && old.second == start + span)
        return;
    m_timeAxis->setRange(start, start + span);
    Q_EMIT visibleRangeChanged(start, start + span);
}

std::pair<double, double> ScoreChartView::visibleRange() const
{
    return {m_timeAxis->min(), m_timeAxis->max()};
}

void ScoreChartView::resetZoom()
{
    setVisibleRange(0.0, fullSpan());
}

void ScoreChartView::zoomAround(double anchor, double factor)
{
    const auto [from, to] = visibleRange();
    const double span = to - from;
    const double newSpan = span * factor;
    if (span <= 0.0 || anchor < from || anchor > to) {
        setVisibleRange(anchor - newSpan / 2.0, anchor + newSpan / 2.0);
        return;
    }
    // Clamp the span first, so at the zoom limit the range does not creep sideways.
    const double full = fullSpan();
    const double clamped = std::clamp(newSpan, std::min(MinimumSpan, full), full);
    const double relative = (anchor - from) / span;
    const double start = anchor - relative * clamped;
    setVisibleRange(start, start + clamped);
}

void ScoreChartView::panBy(double timestamps)
{
    const auto [from, to] = visibleRange();
    setVisibleRange(from + timestamps, to + timestamps);
}

QPointF ScoreChartView::chartPosition(const QPointF &viewportPos) const
{
    return chart()->mapFromScene(mapToScene(viewportPos.toPoint()));
}

bool ScoreChartView::isInPlotArea(const QPointF &viewportPos) const
{
    // One pixel of slack: positions computed from data are rounded to whole pixels, so a click
    // aimed at t = 0 or t = T-1 can land just outside the exact plot rectangle.
    return chart()->plotArea().adjusted(-1, -1, 1, 1).contains(chartPosition(viewportPos));
}

double ScoreChartView::timeAt(const QPointF &viewportPos) const
{
    return chart()->mapToValue(chartPosition(viewportPos)).x();
}

void ScoreChartView::seekTo(const QPointF &viewportPos)
{
    const double x = timeAt(viewportPos);
    const int t = std::clamp(int(std::lround(x)), 0, m_length - 1);
    if (t == m_lastSeek)
        return;
    m_lastSeek = t;
    Q_EMIT seekRequested(t);
}

void ScoreChartView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_length <= 0 || chart()->series().isEmpty()
        || !isInPlotArea(event->position())) {
        QChartView::mousePressEvent(event);
        return;
    }
    m_dragging = true;
    m_lastSeek = -1;
    seekTo(event->position());
    event->accept();
}

void ScoreChartView::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging) {
        QChartView::mouseMoveEvent(event);
        return;
    }
    // Outside the plot area the time is clamped, so dragging past an edge scrubs to the end.
    seekTo(event->position());
    event->accept();
}

void ScoreChartView::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragging || event->button() != Qt::LeftButton) {
        QChartView::mouseReleaseEvent(event);
        return;
    }
    seekTo(event->position());
    m_dragging = false;
    event->accept();
}

void ScoreChartView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_length <= 0) {
        QChartView::mouseDoubleClickEvent(event);
        return;
    }
    resetZoom();
    event->accept();
}

void ScoreChartView::wheelEvent(QWheelEvent *event)
{
    if (m_length <= 0 || chart()->series().isEmpty()) {
        QChartView::wheelEvent(event);
        return;
    }
    const QPoint delta = event->angleDelta();
    const auto [from, to] = visibleRange();
    const bool horizontal = delta.x() != 0 || (event->modifiers() & Qt::ShiftModifier);
    if (horizontal) {
        // Some platforms turn Shift+wheel into a horizontal delta themselves; take whichever
        // component is set.
        const int amount = delta.x() != 0 ? delta.x() : delta.y();
        panBy(-amount / 120.0 * PanPerNotch * (to - from));
    } else if (delta.y() != 0) {
        zoomAround(timeAt(event->position()), std::pow(ZoomPerNotch, delta.y() / 120.0));
    }
    event->accept();
}

} // namespace failurespot
