#pragma once

// Curves and look-ups shared by the score panel's tests.

#include "scorechartview.h"
#include "scorepanel.h"

#include <QAbstractSeries>
#include <QApplication>
#include <QChart>
#include <QWheelEvent>

namespace failurespot::testing {

inline TrajectoryCurves rampCurves(int length, const QString &key = QStringLiteral("traj-a"))
{
    TrajectoryCurves curves;
    curves.key = key;
    curves.length = length;
    curves.scores = Eigen::VectorXf::LinSpaced(length, 0.0f, 1.0f);
    curves.band = Eigen::VectorXf::Constant(length, 0.8f);
    curves.pseudoLabel = Eigen::VectorXf::Zero(length);
    curves.detectedOnset = -1;
    return curves;
}

// Ten timestamps with alarms picked by hand; t = 3 and t = 6 sit exactly on the band, which
// counts as an alarm (p_t >= b(t)).
inline TrajectoryCurves handMadeCurves()
{
    TrajectoryCurves curves;
    curves.key = QStringLiteral("hand-made");
    curves.length = 10;
    curves.scores.resize(10);
    curves.scores << 0.1f, 0.2f, 0.7f, 0.5f, 0.9f, 0.3f, 0.6f, 0.6f, 0.2f, 0.95f;
    curves.band = Eigen::VectorXf::Constant(10, 0.5f);
    curves.band[6] = 0.6f;
    curves.pseudoLabel = Eigen::VectorXf::LinSpaced(10, 0.0f, 1.0f);
    curves.detectedOnset = 2;
    curves.alpha = 0.1;
    return curves;
}

inline QAbstractSeries *seriesNamed(ScorePanel &panel, const QString &name)
{
    const auto all = panel.chartView()->chart()->series();
    for (QAbstractSeries *series : all) {
        if (series->name() == name)
            return series;
    }
    return nullptr;
}

inline void sendWheel(QWidget *viewport, const QPoint &pos, const QPoint &angleDelta,
               Qt::KeyboardModifiers modifiers = {})
{
    QWheelEvent event(pos, viewport->mapToGlobal(pos), QPoint(), angleDelta, Qt::NoButton,
                      modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &event);
}

} // namespace failurespot::testing
