#include "componentplotview.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// Above this many timestamps the lines are denser than the pixels: antialiasing only costs.
constexpr int kAntialiasedLength = 400;

QString signedValue(double v)
{
    return std::isfinite(v) ? QString::asprintf("%+.2f", v) : QStringLiteral("–");
}

} // namespace

ComponentPlotView::ComponentPlotView(QWidget *parent)
    : TimeStripView(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ComponentPlotView::setLines(std::vector<Line> lines, double limit)
{
    m_lines = std::move(lines);
    m_limit = limit > 0.0 ? limit : 3.0;
    update();
}

void ComponentPlotView::clearLines()
{
    setLines({}, m_limit);
}

int ComponentPlotView::topMargin() const
{
    // Half a label's height, so the top tick's label is not cut off.
    return fontMetrics().height() / 2 + 2;
}

int ComponentPlotView::bottomMargin() const
{
    return topMargin();
}

double ComponentPlotView::yOf(double value) const
{
    const QRectF plot = plotRect();
    const double clipped = std::clamp(value, -m_limit, m_limit);
    return plot.center().y() - clipped / m_limit * plot.height() / 2.0;
}

QSize ComponentPlotView::sizeHint() const
{
    return {400, 120};
}

QSize ComponentPlotView::minimumSizeHint() const
{
    return {160, 60};
}

void ComponentPlotView::paintContent(QPainter &painter)
{
    const QRectF plot = plotRect();
    const QColor grid = palette().color(QPalette::Mid);
    QColor tickLine = grid;
    tickLine.setAlphaF(0.3f);
    painter.setPen(QPen(tickLine, 1.0));
    for (double t : timeTicks())
        if (xOf(t) >= plot.left() - 0.5 && xOf(t) <= plot.right() + 0.5)
            painter.drawLine(QPointF(xOf(t), plot.top()), QPointF(xOf(t), plot.bottom()));
    painter.setFont(smallFont());
    // The range and zero: labels left of the plot, where the score chart has its y-axis labels.
    for (double v : {m_limit, 0.0, -m_limit}) {
        const double y = yOf(v);
        QColor line = grid;
        line.setAlphaF(v == 0.0 ? 0.9f : 0.45f);
        painter.setPen(QPen(line, 1.0, v == 0.0 ? Qt::SolidLine : Qt::DotLine));
        painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        painter.setPen(palette().color(QPalette::Text));
        const QString label = v == 0.0 ? QStringLiteral("0") : QString::asprintf("%+gσ", v).replace(u'-', QChar(0x2212));
        painter.drawText(QRectF(0.0, y - 10.0, plot.left() - 4.0, 20.0), Qt::AlignRight | Qt::AlignVCenter | Qt::TextDontClip, label);
    }

    painter.save();
    painter.setClipRect(plot.adjusted(-1, -2, 1, 2));
    painter.setRenderHint(QPainter::Antialiasing, length() <= kAntialiasedLength);
    const auto [from, to] = visibleRange();
    const int first = std::max(0, int(std::floor(from)) - 1);
    for (const Line &line : m_lines) {
        const int last = std::min(int(line.values.size()) - 1, int(std::ceil(to)) + 1);
        QPainterPath path;
        bool drawing = false;
        int points = 0;
        for (int t = first; t <= last; ++t) {
            const float v = line.values[t];
            if (!std::isfinite(v)) {
                drawing = false;
                continue;
            }
            const QPointF p(xOf(t), yOf(v));
            if (drawing)
                path.lineTo(p);
            else
                path.moveTo(p);
            drawing = true;
            ++points;
        }
        QPen pen = line.pen;
        if (points == 1) { // a one-step trajectory: a dot, since a path of one point draws nothing
            pen.setWidthF(pen.widthF() * 3.0);
            pen.setCapStyle(Qt::RoundCap);
            painter.setPen(pen);
            painter.drawPoint(path.currentPosition());
            continue;
        }
        painter.setPen(pen);
        painter.drawPath(path);
    }
    painter.restore();
}

QString ComponentPlotView::toolTipAt(const QPointF &position) const
{
    const int t = std::clamp(int(std::lround(timeAt(position.x()))), 0, length() - 1);
    QStringList parts;
    for (const Line &line : m_lines)
        if (t < line.values.size())
            parts << QStringLiteral("%1 %2 σ").arg(line.name, signedValue(line.values[t]));
    return parts.isEmpty() ? QString() : tr("t %1: %2").arg(t).arg(parts.join(QStringLiteral(", ")));
}

} // namespace failurespot
