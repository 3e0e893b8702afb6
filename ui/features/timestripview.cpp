#include "timestripview.h"

#include "featurecolours.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// Until the integrator aligns the strip: room for short row labels left, a little right.
constexpr int kDefaultLeft = 40;
constexpr int kDefaultRight = 12;
// The score chart's wheel steps, so one notch does the same over either view.
constexpr double kZoomPerNotch = 0.8;
constexpr double kPanPerNotch = 0.1;

} // namespace

TimeStripView::TimeStripView(QWidget *parent)
    : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    // Clicks seek, keys stay with the window's shortcuts.
    setFocusPolicy(Qt::NoFocus);
    setCursor(Qt::CrossCursor);
}

void TimeStripView::setLength(int length)
{
    m_length = std::max(0, length);
    m_from = 0.0;
    m_to = std::max(1.0, double(m_length - 1));
    m_playhead = 0.0;
    m_dragging = false;
    update();
}

void TimeStripView::setPlotColumns(int left, int right)
{
    if (left == m_left && right == m_right)
        return;
    m_left = left;
    m_right = right;
    update();
}

void TimeStripView::setVisibleRange(double from, double to)
{
    if (to <= from)
        return;
    m_from = from;
    m_to = to;
    update();
}

void TimeStripView::setPlayhead(double t)
{
    if (t == m_playhead)
        return;
    m_playhead = t;
    update();
}

void TimeStripView::setTimeTicks(const QList<double> &ticks)
{
    if (ticks == m_ticks)
        return;
    m_ticks = ticks;
    update();
}

void TimeStripView::setMessage(const QString &message)
{
    if (message == m_message)
        return;
    m_message = message;
    update();
}

QRectF TimeStripView::plotRect() const
{
    const bool aligned = m_left >= 0 && m_right > m_left;
    const double left = aligned ? m_left : kDefaultLeft;
    const double right = aligned ? m_right : width() - kDefaultRight;
    return QRectF(QPointF(left, topMargin()), QPointF(right, height() - bottomMargin()));
}

double TimeStripView::xOf(double t) const
{
    const QRectF plot = plotRect();
    return plot.left() + (t - m_from) / (m_to - m_from) * plot.width();
}

double TimeStripView::timeAt(double x) const
{
    const QRectF plot = plotRect();
    return plot.width() > 0 ? m_from + (x - plot.left()) / plot.width() * (m_to - m_from) : m_from;
}

bool TimeStripView::darkTheme() const
{
    return featurecolours::isDark(palette());
}

QFont TimeStripView::smallFont() const
{
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    return f;
}

QString TimeStripView::toolTipAt(const QPointF &) const
{
    return {};
}

bool TimeStripView::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        const QString text = m_message.isEmpty() && m_length > 0 ? toolTipAt(help->pos()) : QString();
        if (text.isEmpty()) {
            QToolTip::hideText();
            event->ignore();
        } else {
            QToolTip::showText(help->globalPos(), text, this);
        }
        return true;
    }
    return QWidget::event(event);
}

void TimeStripView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    if (!m_message.isEmpty() || m_length == 0) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(rect().adjusted(8, 4, -8, -4), Qt::AlignCenter | Qt::TextWordWrap, m_message);
        return;
    }
    paintContent(painter);
    const QRectF plot = plotRect();
    if (m_playhead < m_from || m_playhead > m_to)
        return;
    // A light halo under the line keeps the cursor visible over the darkest heatmap cells.
    const double x = xOf(m_playhead);
    const bool dark = darkTheme();
    painter.setRenderHint(QPainter::Antialiasing, false);
    QPen halo(dark ? QColor(0, 0, 0, 140) : QColor(255, 255, 255, 170), 3.5);
    painter.setPen(halo);
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    painter.setPen(featurecolours::playheadPen(dark));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
}

void TimeStripView::seekTo(double x)
{
    const int t = std::clamp(int(std::lround(timeAt(x))), 0, m_length - 1);
    if (t == m_lastSeek)
        return;
    m_lastSeek = t;
    Q_EMIT seekRequested(t);
}

void TimeStripView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_length <= 0 || !m_message.isEmpty()
        || !plotRect().adjusted(-1, -1, 1, 1).contains(event->position())) {
        QWidget::mousePressEvent(event);
        return;
    }
    m_dragging = true;
    m_lastSeek = -1;
    seekTo(event->position().x());
    event->accept();
}

void TimeStripView::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging) {
        QWidget::mouseMoveEvent(event);
        return;
    }
    seekTo(event->position().x());
    event->accept();
}

void TimeStripView::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragging || event->button() != Qt::LeftButton) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    seekTo(event->position().x());
    m_dragging = false;
    event->accept();
}

void TimeStripView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_length <= 0) {
        QWidget::mouseDoubleClickEvent(event);
        return;
    }
    Q_EMIT zoomResetRequested();
    event->accept();
}

void TimeStripView::wheelEvent(QWheelEvent *event)
{
    if (m_length <= 0 || !m_message.isEmpty()) {
        QWidget::wheelEvent(event);
        return;
    }
    const QPoint delta = event->angleDelta();
    if (delta.x() != 0 || (event->modifiers() & Qt::ShiftModifier)) {
        const int amount = delta.x() != 0 ? delta.x() : delta.y();
        Q_EMIT panRequested(-amount / 120.0 * kPanPerNotch * (m_to - m_from));
    } else if (delta.y() != 0) {
        Q_EMIT zoomRequested(timeAt(event->position().x()), std::pow(kZoomPerNotch, delta.y() / 120.0));
    }
    event->accept();
}

} // namespace failurespot
