#pragma once

#include "timestripview.h"

#include "data/trajectory.h"

#include <QImage>
#include <QStringList>

namespace failurespot {

// A heatmap of a trajectory's feature summaries over time: one row per summary (top to
// bottom in the given order), one column per timestamp, coloured on a diverging scale
// symmetric about zero. Row labels sit left of the plot area, in the room the score chart's
// y-axis labels take below it.
class FeatureHeatmapView : public TimeStripView
{
    Q_OBJECT

public:
    explicit FeatureHeatmapView(QWidget *parent = nullptr);

    // values: T x rows (rows are timestamps, as everywhere in core/); `limit` is the value
    // that takes the scale's end colours. rowDetails describe each row in the tooltip.
    void setValues(const RowMatrixXf &values, const QStringList &rowLabels, const QStringList &rowDetails, double limit);
    void clearValues();

    int rowCount() const { return int(m_labels.size()); }
    QStringList rowLabels() const { return m_labels; }
    // The value drawn at (timestamp, row) and the colour it was given, for tests.
    float valueAt(int t, int row) const;
    QColor colourAt(int t, int row) const;
    // The row under a widget position (-1 outside the rows).
    int rowAt(double y) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintContent(QPainter &painter) override;
    QString toolTipAt(const QPointF &position) const override;
    void changeEvent(QEvent *event) override;

private:
    void rebuildImage();

    RowMatrixXf m_values;
    QStringList m_labels;
    QStringList m_details;
    double m_limit = 2.5;
    QImage m_image; // one pixel per cell: columns are timestamps, rows are summaries
};

} // namespace failurespot
