#include "scorepanel.h"

#include "scorechartview.h"
#include "scorecurvestyle.h"

#include <QAreaSeries>
#include <QChart>
#include <QEvent>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {
constexpr int kAntialiasedLength = 400;
}

namespace {

QList<QPointF> pointsOf(const Eigen::VectorXf &values, int length)
{
    const int n = std::min<int>(int(values.size()), length);
    QList<QPointF> points;
    points.reserve(n);
    for (int t = 0; t < n; ++t)
        points.append(QPointF(t, values[t]));
    return points;
}

QList<QPointF> verticalLine(double x, double top)
{
    return {QPointF(x, 0.0), QPointF(x, top)};
}

// Probabilities keep the [0, 1] axis; a cumulative score (SAFE-MLP's s_t) grows past 1 and
// gets an axis that holds it and its band.
double axisTop(const Eigen::VectorXf &scores, const Eigen::VectorXf &band)
{
    double top = 1.0;
    for (const Eigen::VectorXf *v : {&scores, &band})
        for (float x : *v)
            if (std::isfinite(x))
                top = std::max(top, double(x));
    return top > 1.0 ? top * 1.05 : 1.0;
}

} // namespace

ScorePanel::ScorePanel(QWidget *parent)
    : QWidget(parent)
{
    m_chart = new QChart;
    m_chart->setAnimationOptions(QChart::NoAnimation);
    m_chart->setBackgroundRoundness(0);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_chart->legend()->setAlignment(Qt::AlignTop);

    m_axisX = new QValueAxis(m_chart);
    m_axisX->setLabelFormat(QStringLiteral("%d"));
    m_axisY = new QValueAxis(m_chart);
    m_axisY->setRange(0.0, 1.0);
    m_axisY->setTickCount(3);
    m_chart->addAxis(m_axisX, Qt::AlignBottom);
    m_chart->addAxis(m_axisY, Qt::AlignLeft);

    // Added back to front: the shaded segment stays behind the curves.
    m_segmentUpper = new QLineSeries(m_chart);
    m_segmentLower = new QLineSeries(m_chart);
    m_segment = new QAreaSeries(m_segmentUpper, m_segmentLower);
    m_segment->setName(tr("label"));
    addSeries(m_segment);
    m_pseudo = new QLineSeries;
    m_pseudo->setName(tr("weak"));
    addSeries(m_pseudo);
    m_band = new QLineSeries;
    addSeries(m_band);
    m_score = new QLineSeries;
    m_score->setName(tr("p(t)"));
    addSeries(m_score);
    m_onset = new QLineSeries;
    addSeries(m_onset);
    m_alarms = new QScatterSeries;
    m_alarms->setName(tr("alarms"));
    m_alarms->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    m_alarms->setMarkerSize(6.0);
    addSeries(m_alarms);
    m_playheadLine = new QLineSeries;
    m_playheadLine->setName(tr("playhead"));
    addSeries(m_playheadLine);

    m_view = new ScoreChartView(m_chart, m_axisX, this);
    connect(m_view, &ScoreChartView::seekRequested, this, &ScorePanel::seekRequested);
    connect(m_view, &ScoreChartView::visibleRangeChanged, this, &ScorePanel::visibleRangeChanged);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);

    m_darkTheme = ScoreCurveStyle::isDark(palette());
    applyTheme();
    clear();
}

void ScorePanel::addSeries(QAbstractSeries *series)
{
    m_chart->addSeries(series);
    series->attachAxis(m_axisX);
    series->attachAxis(m_axisY);
}

void ScorePanel::setCurves(const TrajectoryCurves &curves)
{
    const bool sameTrajectory = curves.key == m_key && curves.length == m_length;
    if (curves.key != m_key) {
        m_segmentDev = -1;
        m_segmentRec = -1;
        m_playhead = 0.0;
    }
    m_key = curves.key;
    m_length = std::max(0, curves.length);
    // Antialiasing costs about half of a repaint; above a few hundred steps the curves are
    // denser than the pixels and gain nothing from it (bench_workbench measures the redraw).
    m_view->setRenderHint(QPainter::Antialiasing, m_length <= kAntialiasedLength);
    if (m_length == 0) {
        clear();
        return;
    }
    // The range goes first: changing it after the points would map every point twice.
    const auto [from, to] = visibleRange();
    m_view->setLength(m_length);
    if (sameTrajectory)
        m_view->setVisibleRange(from, to);
    else
        m_view->resetZoom();
    m_axisX->setVisible(true);
    m_axisY->setVisible(true);

    m_yTop = axisTop(curves.scores, curves.band);
    m_axisY->setRange(0.0, m_yTop);
    m_score->setName(curves.scoreName);
    const QList<QPointF> scores = pointsOf(curves.scores, m_length);
    m_chart->setTitle(scores.isEmpty() ? m_message : QString());
    const QList<QPointF> band = pointsOf(curves.band, m_length);
    m_score->replace(scores);
    m_score->setVisible(!scores.isEmpty());
    m_band->replace(band);
    m_band->setName(tr("band α=%1").arg(curves.alpha, 0, 'f', 2));
    m_band->setVisible(!band.isEmpty());
    const QList<QPointF> pseudo = pointsOf(curves.pseudoLabel, m_length);
    m_pseudo->replace(pseudo);
    m_pseudo->setVisible(!pseudo.isEmpty());

    QList<QPointF> alarms;
    const qsizetype n = std::min(scores.size(), band.size());
    for (qsizetype t = 0; t < n; ++t) {
        if (scores[t].y() >= band[t].y())
            alarms.append(scores[t]);
    }
    m_alarms->replace(alarms);
    m_alarms->setVisible(!alarms.isEmpty());

    const bool hasOnset = curves.detectedOnset >= 0 && curves.detectedOnset < m_length;
    m_onset->replace(hasOnset ? verticalLine(curves.detectedOnset, m_yTop) : QList<QPointF>());
    m_onset->setName(tr("τ = %1").arg(curves.detectedOnset));
    m_onset->setVisible(hasOnset);

    m_playhead = std::clamp(m_playhead, 0.0, double(m_length - 1));
    updateSegment();
    updatePlayhead();
}

void ScorePanel::setMessage(const QString &message)
{
    m_message = message;
    if (m_length > 0 && m_score->count() == 0)
        m_chart->setTitle(m_message);
}

QString ScorePanel::title() const
{
    return m_chart->title();
}

void ScorePanel::clear()
{
    m_key.clear();
    m_length = 0;
    m_segmentDev = -1;
    m_segmentRec = -1;
    m_playhead = 0.0;
    m_view->setLength(0);
    const std::initializer_list<QXYSeries *> curves = {m_score, m_band, m_pseudo, m_alarms, m_onset};
    for (QXYSeries *series : curves) {
        series->clear();
        series->setVisible(false);
    }
    updateSegment();
    updatePlayhead();
    m_axisX->setRange(0.0, 1.0);
    m_axisX->setVisible(false);
    m_axisY->setVisible(false);
    m_chart->setTitle(tr("No trajectory selected"));
}

void ScorePanel::setAnnotatedSegment(int tDev, int tRec)
{
    m_segmentDev = tDev;
    m_segmentRec = tRec;
    updateSegment();
}

void ScorePanel::updateSegment()
{
    if (m_length <= 0 || m_segmentDev < 0 || m_segmentDev >= m_length) {
        m_segmentUpper->clear();
        m_segmentLower->clear();
        m_segment->setVisible(false);
        return;
    }
    const int last = m_length - 1;
    const int from = m_segmentDev;
    const int to = m_segmentRec < 0 ? last : std::clamp(m_segmentRec, from, last);
    m_segmentUpper->replace({QPointF(from, m_yTop), QPointF(to, m_yTop)});
    m_segmentLower->replace({QPointF(from, 0.0), QPointF(to, 0.0)});
    m_segment->setVisible(true);
}

void ScorePanel::setPlayhead(double t)
{
    if (m_length <= 0)
        return;
    m_playhead = std::clamp(t, 0.0, double(m_length - 1));
    updatePlayhead();
    const auto [from, to] = visibleRange();
    if (m_playhead < from || m_playhead > to) {
        // Centre the playhead: during playback this leaves half a span of context behind it.
        const double half = (to - from) / 2.0;
        m_view->setVisibleRange(m_playhead - half, m_playhead + half);
    }
}

void ScorePanel::updatePlayhead()
{
    // The playhead stays a visible series, only emptied, so its hidden legend marker is never
    // shown again by a visibility change.
    m_playheadLine->replace(m_length > 0 ? verticalLine(m_playhead, m_yTop) : QList<QPointF>());
}

void ScorePanel::setVisibleRange(double from, double to)
{
    m_view->setVisibleRange(from, to);
}

std::pair<double, double> ScorePanel::visibleRange() const
{
    return m_view->visibleRange();
}

void ScorePanel::resetZoom()
{
    m_view->resetZoom();
}

void ScorePanel::zoomIn()
{
    m_view->zoomAround(m_playhead, 0.5);
}

void ScorePanel::zoomOut()
{
    m_view->zoomAround(m_playhead, 2.0);
}

QPoint ScorePanel::viewPositionOf(double t, double y) const
{
    const QPointF chartPos = m_chart->mapToPosition(QPointF(t, y), m_score);
    return m_view->mapFromScene(m_chart->mapToScene(chartPos));
}

int ScorePanel::alarmCount() const
{
    return int(m_alarms->count());
}

QXYSeries *ScorePanel::seriesFor(Curve curve) const
{
    switch (curve) {
    case Curve::Score: return m_score;
    case Curve::Band: return m_band;
    case Curve::PseudoLabel: return m_pseudo;
    case Curve::Alarms: return m_alarms;
    case Curve::Onset: return m_onset;
    case Curve::Segment: return m_segmentUpper;
    case Curve::Playhead: return m_playheadLine;
    }
    return nullptr;
}

int ScorePanel::seriesPointCount(const QString &seriesName) const
{
    for (Curve curve : {Curve::Score, Curve::Band, Curve::PseudoLabel, Curve::Alarms, Curve::Onset,
                        Curve::Segment, Curve::Playhead}) {
        if (curveName(curve) == seriesName)
            return int(seriesFor(curve)->count());
    }
    return -1;
}

QList<QPointF> ScorePanel::curvePoints(Curve curve) const
{
    return seriesFor(curve)->points();
}

bool ScorePanel::isCurveVisible(Curve curve) const
{
    if (curve == Curve::Segment)
        return m_segment->isVisible();
    return seriesFor(curve)->isVisible() && seriesFor(curve)->count() > 0;
}

QString ScorePanel::curveName(Curve curve) const
{
    if (curve == Curve::Segment)
        return m_segment->name();
    return seriesFor(curve)->name();
}

void ScorePanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() != QEvent::PaletteChange)
        return;
    const bool dark = ScoreCurveStyle::isDark(palette());
    if (dark == m_darkTheme)
        return;
    m_darkTheme = dark;
    applyTheme();
}

void ScorePanel::applyTheme()
{
    m_chart->setTheme(m_darkTheme ? QChart::ChartThemeDark : QChart::ChartThemeLight);
    const ScoreCurveStyle style = ScoreCurveStyle::forTheme(m_darkTheme, m_alarms->markerSize());
    m_score->setPen(style.score);
    m_band->setPen(style.band);
    m_pseudo->setPen(style.pseudoLabel);
    m_alarms->setColor(style.alarm);
    m_alarms->setBorderColor(style.alarm);
    // A light marker paints every alarm in one pass; the default creates one graphics item per
    // point, which costs milliseconds per redraw once a trajectory has hundreds of alarms.
    m_alarms->setLightMarker(style.alarmMarker);
    m_onset->setPen(style.onset);
    m_segment->setPen(Qt::NoPen);
    m_segment->setBrush(style.segment);
    m_playheadLine->setPen(style.playhead);
    // The playhead is obvious on screen; a legend entry for it would only take space.
    for (QLegendMarker *marker : m_chart->legend()->markers(m_playheadLine))
        marker->setVisible(false);
}

} // namespace failurespot
