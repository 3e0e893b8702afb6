#pragma once

#include <QChartView>
#include <utility>

class QValueAxis;

namespace failurespot {

// The chart view of the score panel. It owns the time-axis navigation (seek by click or drag,
// wheel zoom and pan) so the panel's buttons and the mouse share one clamping rule.
class ScoreChartView : public QChartView
{
    Q_OBJECT

public:
    // The minimum zoom span, in timestamps: closer than this a trajectory shows too few
    // samples to read a trend.
    static constexpr double MinimumSpan = 10.0;

    ScoreChartView(QChart *chart, QValueAxis *timeAxis, QWidget *parent = nullptr);

    // T; 0 means no trajectory, which disables seeking and navigation.
    void setLength(int length);
    int length() const { return m_length; }

    void setVisibleRange(double from, double to);
    std::pair<double, double> visibleRange() const;
    void resetZoom();
    // factor < 1 zooms in. The anchor keeps its place on screen; an anchor outside the visible
    // range is centred instead, so zooming around an off-screen playhead brings it into view.
    void zoomAround(double anchor, double factor);
    void panBy(double timestamps);

Q_SIGNALS:
    void seekRequested(int t);
    void visibleRangeChanged(double from, double to);

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    double fullSpan() const;
    QPointF chartPosition(const QPointF &viewportPos) const;
    bool isInPlotArea(const QPointF &viewportPos) const;
    double timeAt(const QPointF &viewportPos) const;
    void seekTo(const QPointF &viewportPos);

    QValueAxis *m_timeAxis = nullptr;
    int m_length = 0;
    bool m_dragging = false;
    int m_lastSeek = -1;
};

} // namespace failurespot
