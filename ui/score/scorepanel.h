#pragma once

#include "trajectorycurves.h"

#include <QList>
#include <QPointF>
#include <QWidget>
#include <utility>

class QAbstractSeries;
class QAreaSeries;
class QChart;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QXYSeries;

namespace failurespot {

class ScoreChartView;

// A failure detector's output over one trajectory, on the video's time axis (x = t).
// Call setCurves() for a trajectory, then setAnnotatedSegment() for its annotation: a new key
// drops the previous trajectory's segment, zoom and playhead; a refresh of the same key and
// length (a retrained model) keeps them.
class ScorePanel : public QWidget
{
    Q_OBJECT

public:
    enum class Curve { Score, Band, PseudoLabel, Alarms, Onset, Segment, Playhead };

    explicit ScorePanel(QWidget *parent = nullptr);

    void setCurves(const TrajectoryCurves &curves);
    // Shown as the chart's title while a trajectory has no scores: "Training the detector…",
    // or why no detector can be trained on this file.
    void setMessage(const QString &message);
    QString title() const;
    void clear();
    // tDev = -1: no segment; tRec = -1: the failure lasts to the end of the trajectory.
    void setAnnotatedSegment(int tDev, int tRec);

    void setPlayhead(double t);
    double playhead() const { return m_playhead; }

    void setVisibleRange(double from, double to);
    std::pair<double, double> visibleRange() const;
    void resetZoom();
    void zoomIn();
    void zoomOut();

    int length() const { return m_length; }
    QString key() const { return m_key; }

    // For tests and tooltips: what is drawn, read back from the series themselves.
    ScoreChartView *chartView() const { return m_view; }
    QPoint viewPositionOf(double t, double y) const;
    int alarmCount() const;
    int seriesPointCount(const QString &seriesName) const;
    QList<QPointF> curvePoints(Curve curve) const;
    bool isCurveVisible(Curve curve) const;
    QString curveName(Curve curve) const;

Q_SIGNALS:
    void seekRequested(int t);
    void visibleRangeChanged(double from, double to);

protected:
    void changeEvent(QEvent *event) override;

private:
    QXYSeries *seriesFor(Curve curve) const;
    void addSeries(QAbstractSeries *series);
    void applyTheme();
    void updateSegment();
    void updatePlayhead();

    QChart *m_chart = nullptr;
    ScoreChartView *m_view = nullptr;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    QLineSeries *m_score = nullptr;
    QLineSeries *m_band = nullptr;
    QLineSeries *m_pseudo = nullptr;
    QScatterSeries *m_alarms = nullptr;
    QLineSeries *m_onset = nullptr;
    QLineSeries *m_segmentUpper = nullptr;
    QLineSeries *m_segmentLower = nullptr;
    QAreaSeries *m_segment = nullptr;
    QLineSeries *m_playheadLine = nullptr;

    QString m_key;
    QString m_message;
    int m_length = 0;
    double m_yTop = 1.0; // top of the y axis: 1 for probabilities
    int m_segmentDev = -1;
    int m_segmentRec = -1;
    double m_playhead = 0.0;
    bool m_darkTheme = false;
};

} // namespace failurespot
