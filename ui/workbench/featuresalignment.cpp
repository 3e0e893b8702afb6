#include "featuresalignment.h"

#include "featurespanel.h"
#include "scorechartview.h"
#include "scorepanel.h"

#include <QChart>
#include <QEvent>
#include <QTimer>
#include <QValueAxis>

#include <cmath>

namespace failurespot {

FeaturesAlignment::FeaturesAlignment(ScorePanel *score, FeaturesPanel *features, QObject *parent)
    : QObject(parent)
    , m_score(score)
    , m_features(features)
{
    QChart *chart = m_score->chartView()->chart();
    connect(chart, &QChart::plotAreaChanged, this, &FeaturesAlignment::scheduleAlign);
    for (QAbstractAxis *axis : chart->axes(Qt::Horizontal))
        if (auto *time = qobject_cast<QValueAxis *>(axis)) {
            connect(time, &QValueAxis::rangeChanged, this, &FeaturesAlignment::scheduleAlign);
            connect(time, &QValueAxis::tickCountChanged, this, &FeaturesAlignment::scheduleAlign);
        }
    for (QObject *watched : {static_cast<QObject *>(m_features), static_cast<QObject *>(m_score->chartView()),
                             static_cast<QObject *>(m_score->chartView()->viewport())})
        watched->installEventFilter(this);
    align();
}

void FeaturesAlignment::scheduleAlign()
{
    // After the event: a filter sees a resize before the chart view resizes its chart, and the
    // chart lays itself out later still; measuring then would keep a stale plot area.
    if (m_scheduled)
        return;
    m_scheduled = true;
    QTimer::singleShot(0, this, [this] {
        m_scheduled = false;
        align();
    });
}

void FeaturesAlignment::align()
{
    const ScoreChartView *view = m_score->chartView();
    const QChart *chart = view->chart();
    const QRect plot = view->mapFromScene(chart->mapToScene(chart->plotArea())).boundingRect();
    // Through the common window: the two panels need not share a parent.
    const QWidget *window = m_features->window();
    const QPoint left = view->viewport()->mapTo(window, plot.topLeft());
    const QPoint right = view->viewport()->mapTo(window, plot.topRight());
    m_features->setPlotColumns(m_features->mapFrom(window, left).x(), m_features->mapFrom(window, right).x());
    m_features->setTimeTicks(timeTicks());
}

QList<double> FeaturesAlignment::timeTicks() const
{
    const QList<QAbstractAxis *> axes = m_score->chartView()->chart()->axes(Qt::Horizontal);
    const auto *axis = axes.isEmpty() ? nullptr : qobject_cast<const QValueAxis *>(axes.first());
    QList<double> ticks;
    if (!axis || !axis->isVisible() || axis->max() <= axis->min())
        return ticks;
    if (axis->tickType() == QValueAxis::TicksDynamic && axis->tickInterval() > 0.0) {
        const double first = axis->tickAnchor() + std::ceil((axis->min() - axis->tickAnchor()) / axis->tickInterval()) * axis->tickInterval();
        for (double t = first; t <= axis->max() + 1e-9; t += axis->tickInterval())
            ticks << t;
        return ticks;
    }
    for (int i = 0; i < axis->tickCount(); ++i)
        ticks << axis->min() + (axis->max() - axis->min()) * i / std::max(1, axis->tickCount() - 1);
    return ticks;
}

bool FeaturesAlignment::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::Resize:
    case QEvent::Move:
    case QEvent::Show:
        scheduleAlign();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace failurespot
