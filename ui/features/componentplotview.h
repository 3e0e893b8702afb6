#pragma once

#include "timestripview.h"

#include <Eigen/Core>
#include <QPen>
#include <QString>

#include <vector>

namespace failurespot {

// Lines over a trajectory's timestamps on a fixed symmetric y-range (standard deviations of
// the dataset), so the same value sits at the same height in every trajectory. Values beyond
// the range are drawn at its edge; missing values (NaN) break the line.
class ComponentPlotView : public TimeStripView
{
    Q_OBJECT

public:
    struct Line
    {
        QString name;
        Eigen::VectorXf values; // T
        QPen pen;
    };

    explicit ComponentPlotView(QWidget *parent = nullptr);

    void setLines(std::vector<Line> lines, double limit);
    void clearLines();
    const std::vector<Line> &lines() const { return m_lines; }
    double limit() const { return m_limit; }
    // Where a value is drawn (clipped to the range), for tests.
    double yOf(double value) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    int topMargin() const override;
    int bottomMargin() const override;
    void paintContent(QPainter &painter) override;
    QString toolTipAt(const QPointF &position) const override;

private:
    std::vector<Line> m_lines;
    double m_limit = 3.0;
};

} // namespace failurespot
