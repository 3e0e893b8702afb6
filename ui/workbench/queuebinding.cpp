#include "queuebinding.h"

#include "workbenchcontroller.h"
#include "workbenchwindow.h"

#include "modetable.h"
#include "queuepanel.h"

namespace failurespot {

void bindQueuePanel(WorkbenchWindow &window)
{
    WorkbenchController *c = window.controller();
    QueuePanel *queue = window.queuePanel();
    QObject::connect(c, &WorkbenchController::taxonomyChanged, queue, &QueuePanel::setTaxonomy);
    QObject::connect(c, &WorkbenchController::taxonomyChanged, window.modeTable(), &ModeTable::setTaxonomy);
    QObject::connect(queue, &QueuePanel::currentTrajectoryChanged, c, &WorkbenchController::setCurrentTrajectory);
    QObject::connect(c, &WorkbenchController::trajectoryShown, queue, [queue](int index) {
        if (index >= 0)
            queue->selectTrajectory(index);
    });
    QObject::connect(c, &WorkbenchController::budgetChanged, queue, &QueuePanel::setBudgetProgress);
}

} // namespace failurespot
