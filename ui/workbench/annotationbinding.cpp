#include "annotationbinding.h"

#include "annotationcontroller.h"
#include "annotationpanel.h"
#include "workbenchcontroller.h"
#include "workbenchsession.h"
#include "workbenchwindow.h"

#include "actionregistry.h"
#include "workbenchactions.h"

#include "data/rolloutdataset.h"

#include <QAction>
#include <QStatusBar>

namespace failurespot {

void bindAnnotationPanel(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    AnnotationPanel *panel = window.annotationPanel();
    QObject::connect(c, &WorkbenchController::taxonomyChanged, panel, &AnnotationPanel::setTaxonomy);
    QObject::connect(window.actions()->action(actions::labelEditModes), &QAction::triggered, panel,
                     &AnnotationPanel::modesRequested);
    QObject::connect(panel, &AnnotationPanel::modesRequested, &window, &WorkbenchWindow::showModesDialog);
    QObject::connect(c, &WorkbenchController::opened, panel, [&window, c, panel] {
        panel->showNoTrajectory();
        // Each project has its own annotation controller; its connections go with it.
        AnnotationController *a = c->annotation();
        QObject::connect(a, &AnnotationController::annotationShown, panel, [a, panel](const Annotation &label) {
            panel->showAnnotation(label, a->suggestion(), a->secondsSpent());
            panel->showModeSuggestion(a->modeSuggestion());
        });
        QObject::connect(a, &AnnotationController::error, &window,
                         [&window](const QString &text) { window.statusBar()->showMessage(text, 10000); });
        QObject::connect(a, &AnnotationController::storeFailed, &window,
                         [&window](const QString &text) { window.showError(WorkbenchWindow::tr("Label not saved"), text); });
        QObject::connect(a, &AnnotationController::message, &window,
                         [&window](const QString &text) { window.statusBar()->showMessage(text, 5000); });
    });
    QObject::connect(c, &WorkbenchController::trajectoryShown, panel, [c, panel](int index) {
        if (index < 0) {
            panel->showNoTrajectory();
            return;
        }
        const TrajectoryInfo &t = c->session()->dataset()->trajectory(index);
        panel->showTrajectory(t.key, t.hasSuccess ? std::optional<bool>(t.success) : std::nullopt, t.numTimestamps);
    });
}

} // namespace failurespot
