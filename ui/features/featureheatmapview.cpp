#include "featureheatmapview.h"

#include "featurecolours.h"

#include <QEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

constexpr int kPreferredRowHeight = 13;
constexpr int kMinimumRowHeight = 6;

} // namespace

FeatureHeatmapView::FeatureHeatmapView(QWidget *parent)
    : TimeStripView(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void FeatureHeatmapView::setValues(const RowMatrixXf &values, const QStringList &rowLabels, const QStringList &rowDetails,
                                   double limit)
{
    m_values = values;
    m_labels = rowLabels;
    m_details = rowDetails;
    m_limit = limit;
    rebuildImage();
    updateGeometry();
    update();
}

void FeatureHeatmapView::clearValues()
{
    setValues(RowMatrixXf(), {}, {}, m_limit);
}

void FeatureHeatmapView::rebuildImage()
{
    const int columns = int(m_values.rows()), rows = int(std::min<Eigen::Index>(m_values.cols(), m_labels.size()));
    m_image = QImage();
    if (columns == 0 || rows == 0)
        return;
    m_image = QImage(columns, rows, QImage::Format_RGB32);
    for (int r = 0; r < rows; ++r)
        for (int t = 0; t < columns; ++t)
            m_image.setPixel(t, r, featurecolours::diverging(m_values(t, r), m_limit).rgb());
}

float FeatureHeatmapView::valueAt(int t, int row) const
{
    if (t < 0 || t >= m_values.rows() || row < 0 || row >= m_values.cols())
        return std::nanf("");
    return m_values(t, row);
}

QColor FeatureHeatmapView::colourAt(int t, int row) const
{
    return m_image.valid(t, row) ? QColor(m_image.pixel(t, row)) : QColor();
}

int FeatureHeatmapView::rowAt(double y) const
{
    const QRectF plot = plotRect();
    if (m_image.isNull() || y < plot.top() || y >= plot.bottom())
        return -1;
    return std::clamp(int((y - plot.top()) / plot.height() * m_image.height()), 0, m_image.height() - 1);
}

QSize FeatureHeatmapView::sizeHint() const
{
    return {400, std::max(1, int(m_labels.size())) * kPreferredRowHeight + topMargin() + bottomMargin()};
}

QSize FeatureHeatmapView::minimumSizeHint() const
{
    return {160, std::max(1, int(m_labels.size())) * kMinimumRowHeight + topMargin() + bottomMargin()};
}

void FeatureHeatmapView::changeEvent(QEvent *event)
{
    TimeStripView::changeEvent(event);
    if (event->type() == QEvent::FontChange)
        updateGeometry();
}

void FeatureHeatmapView::paintContent(QPainter &painter)
{
    const QRectF plot = plotRect();
    if (m_image.isNull())
        return;
    // Column t covers [t - 1/2, t + 1/2], so its centre is where the score chart draws t.
    const QRectF target(QPointF(xOf(-0.5), plot.top()), QPointF(xOf(m_image.width() - 0.5), plot.bottom()));
    painter.save();
    painter.setClipRect(plot);
    // Unsmoothed: each cell keeps its colour instead of a blur between neighbours.
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(target, m_image);
    // Hairlines between rows, so a row can be followed across a long trajectory.
    const double rowHeight = plot.height() / m_image.height();
    if (rowHeight >= 8.0) {
        painter.setPen(QPen(palette().color(QPalette::Base), 1.0));
        for (int r = 1; r < m_image.height(); ++r)
            painter.drawLine(QPointF(plot.left(), plot.top() + r * rowHeight), QPointF(plot.right(), plot.top() + r * rowHeight));
    }
    painter.restore();

    painter.setFont(smallFont());
    painter.setPen(palette().color(QPalette::Text));
    const int step = std::max(1, int(std::ceil(painter.fontMetrics().height() / rowHeight))); // labels that fit
    for (int r = 0; r < m_image.height(); r += step) {
        const QRectF label(0.0, plot.top() + r * rowHeight, plot.left() - 4.0, rowHeight);
        painter.drawText(label, Qt::AlignRight | Qt::AlignVCenter | Qt::TextDontClip, m_labels.value(r));
    }
}

QString FeatureHeatmapView::toolTipAt(const QPointF &position) const
{
    const int row = rowAt(position.y());
    if (row < 0)
        return {};
    const int t = std::clamp(int(std::lround(timeAt(position.x()))), 0, length() - 1);
    const float value = valueAt(t, row);
    const QString detail = m_details.value(row);
    return tr("%1 at t %2: %3%4")
        .arg(m_labels.value(row))
        .arg(t)
        .arg(std::isfinite(value) ? QString::asprintf("%+.2f σ", double(value)) : tr("missing"))
        .arg(detail.isEmpty() ? QString() : QStringLiteral("\n") + detail);
}

} // namespace failurespot
