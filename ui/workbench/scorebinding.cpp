#include "scorebinding.h"

#include "annotationcontroller.h"
#include "workbenchcontroller.h"
#include "workbenchwindow.h"

#include "scorepanel.h"

namespace failurespot {

void bindScorePanel(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    ScorePanel *score = window.scorePanel();
    QObject::connect(c, &WorkbenchController::opened, score, [c, score] {
        score->clear();
        // The label's shaded segment: from the onset (none for a clean success) to the recovery.
        QObject::connect(c->annotation(), &AnnotationController::annotationShown, score, [score](const Annotation &a) {
            score->setAnnotatedSegment(a.outcome == Outcome::CleanSuccess ? -1 : a.tDev, a.tRec);
        });
    });
    QObject::connect(c, &WorkbenchController::trajectoryShown, score, [score](int index) {
        if (index < 0)
            score->clear();
    });
    QObject::connect(c, &WorkbenchController::curvesChanged, score, &ScorePanel::setCurves);
    QObject::connect(c, &WorkbenchController::playheadMoved, score, &ScorePanel::setPlayhead);
    QObject::connect(score, &ScorePanel::seekRequested, c, &WorkbenchController::seekTimestamp);
    QObject::connect(c, &WorkbenchController::trainingUnavailableChanged, score, [score](const QString &reason) {
        score->setMessage(reason.isEmpty() ? QString() : WorkbenchWindow::tr("No detector for this file: the Model tab says why"));
    });
}

} // namespace failurespot
