#include "modelbinding.h"

#include "modelsummary.h"
#include "workbenchcontroller.h"
#include "workbenchsession.h"
#include "workbenchtext.h"
#include "workbenchwindow.h"

#include "modelpanel.h"
#include "modetable.h"

#include <QLabel>
#include <QProgressBar>

#include <map>

namespace failurespot {

namespace {

// The versions with their curve, the estimates, the per-mode table, random's reference and the
// status line, from what the session holds now.
void refreshModelPanel(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    WorkbenchSession *s = c->session();
    if (!s)
        return;
    ModelPanel *panel = window.modelPanel();
    const auto model = s->model();
    // The curve's points on today's audit labels, where the worker could score the version again.
    panel->setVersions(s->modelVersions(), model ? model->versionAuroc : std::map<qint64, double>());
    panel->setEstimatesText(estimatesDescription(*s));
    if (model)
        window.modeTable()->setMetrics(model->perMode, modeDiscoverySummary(*model, c->taxonomy()));
    // Random's curve belongs to the model that computed it; a loaded version has none.
    QList<QPointF> reference, byMinutes;
    if (model)
        for (const RandomReferencePoint &p : model->randomReference.points) {
            reference.append(QPointF(p.labels, p.timestampAuroc));
            byMinutes.append(QPointF(p.seconds / 60.0, p.timestampAuroc));
        }
    panel->setRandomReference(reference, model ? model->randomReference.source : QString(), byMinutes);
    panel->setStatusText(model ? WorkbenchWindow::tr("Current model: %1.").arg(c->modelDescription())
                               : WorkbenchWindow::tr("No model yet: pretraining on weak labels from the policy's actions…"));
}

} // namespace

void bindModelPanel(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    ModelPanel *panel = window.modelPanel();
    QLabel *label = window.trainingLabel();
    QProgressBar *bar = window.trainingProgressBar();
    QObject::connect(c, &WorkbenchController::opened, panel, [&window] { refreshModelPanel(window); });
    QObject::connect(c, &WorkbenchController::modelAdopted, panel, [&window] { refreshModelPanel(window); });
    QObject::connect(c, &WorkbenchController::trainingStarted, panel, [panel, label, bar](const QString &what) {
        label->setText(what);
        bar->setRange(0, 0);
        bar->show();
        panel->setTrainingRunning(true, what);
    });
    QObject::connect(c, &WorkbenchController::trainingProgress, panel,
                     [panel, label, bar](TrainingPhase phase, int epoch, int epochs, double validation) {
                         label->setText(trainingPhaseName(phase));
                         bar->setRange(0, std::max(1, epochs));
                         bar->setValue(epoch);
                         // Loading and scoring count trajectories, not epochs: the loss chart waits.
                         if (phase != TrainingPhase::Loading && phase != TrainingPhase::Scoring)
                             panel->setTrainingProgress(epoch, epochs, validation);
                     });
    QObject::connect(c, &WorkbenchController::trainingEnded, panel, [c, panel, label, bar](const QString &outcome) {
        bar->hide();
        label->setText(QFontMetrics(label->font()).elidedText(outcome, Qt::ElideRight, 600));
        label->setToolTip(outcome);
        panel->setTrainingRunning(false, QString());
        if (!c->session() || !c->session()->model())
            panel->setStatusText(outcome); // e.g. why no model could be trained on this data
    });
    QObject::connect(c, &WorkbenchController::noticesChanged, panel, &ModelPanel::setNotices);
    QObject::connect(c, &WorkbenchController::trainingUnavailableChanged, panel, [panel](const QString &reason) {
        if (!reason.isEmpty())
            panel->setStatusText(WorkbenchWindow::tr("No model."));
    });
    QObject::connect(panel, &ModelPanel::retrainRequested, c, &WorkbenchController::retrainNow);
    QObject::connect(panel, &ModelPanel::cancelRequested, c, &WorkbenchController::cancelTraining);
}

} // namespace failurespot
