#pragma once

#include <QList>
#include <QWidget>

#include <utility>

namespace failurespot {

// A painted strip over a trajectory's timestamps whose time axis lines up with another
// chart's: the integrator says where, in this widget's x coordinates, the chart's plot area
// begins and ends, and which timestamps it shows (the score chart's zoom); the strip draws
// timestamp t at the same x as the chart. It draws the playhead, seeks on click and drag, and
// asks (by signal) for the zoom and pan the chart owns, so the two never disagree.
class TimeStripView : public QWidget
{
    Q_OBJECT

public:
    explicit TimeStripView(QWidget *parent = nullptr);

    void setLength(int length); // T; 0: nothing to show
    int length() const { return m_length; }
    void setPlotColumns(int left, int right);
    void setVisibleRange(double from, double to);
    std::pair<double, double> visibleRange() const { return {m_from, m_to}; }
    void setPlayhead(double t);
    double playhead() const { return m_playhead; }
    // The chart's time-axis ticks (timestamps), for vertical grid lines that match its own.
    void setTimeTicks(const QList<double> &ticks);
    const QList<double> &timeTicks() const { return m_ticks; }
    // Shown centred instead of the content (loading, no features, why not).
    void setMessage(const QString &message);
    QString message() const { return m_message; }

    double xOf(double t) const;
    double timeAt(double x) const;

Q_SIGNALS:
    void seekRequested(int t);
    void zoomRequested(double anchor, double factor);
    void panRequested(double timestamps);
    void zoomResetRequested();

protected:
    // The content's area: between the plot columns, with the subclass's top and bottom margins.
    QRectF plotRect() const;
    virtual int topMargin() const { return 2; }
    virtual int bottomMargin() const { return 2; }
    virtual void paintContent(QPainter &painter) = 0;
    // A tooltip for a point of the widget (empty: none).
    virtual QString toolTipAt(const QPointF &position) const;
    bool darkTheme() const;
    QFont smallFont() const;

    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    void seekTo(double x);

    int m_length = 0;
    int m_left = -1; // -1: not aligned yet, use the default insets
    int m_right = -1;
    double m_from = 0.0;
    double m_to = 1.0;
    double m_playhead = 0.0;
    QList<double> m_ticks;
    bool m_dragging = false;
    int m_lastSeek = -1;
    QString m_message;
};

} // namespace failurespot
