#include "resumecontroller.h"

#include "workbenchcontroller.h"
#include "workbenchsession.h"

#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"
#include "workbenchsettings.h"

#include "data/rolloutdataset.h"
#include "store/workassignment.h"

#include <QTimer>

namespace failurespot {

ResumeController::ResumeController(WorkbenchController *controller, QueuePanel *queue, QObject *parent)
    : QObject(parent), m_controller(controller), m_queue(queue)
{
    connect(controller, &WorkbenchController::opened, this, [this] {
        // The first trajectory is on screen at once (the video works while the detector
        // pretrains); when the first model ranks the queue, the top of it is selected unless
        // the annotator has picked a trajectory meanwhile.
        m_followTop = true;
        QTimer::singleShot(0, this, &ResumeController::resume);
    });
    connect(queue, &QueuePanel::currentTrajectoryChanged, this, [this] { m_followTop = false; });
    connect(controller, &WorkbenchController::trajectoryShown, this, [this](int index) {
        if (index < 0)
            return;
        const WorkbenchSession *s = m_controller->session();
        WorkbenchSettings::lastTrajectory(s->fingerprint()).set(s->dataset()->trajectory(index).key);
    });
    connect(controller, &WorkbenchController::modelAdopted, this, &ResumeController::modelAdopted);
}

std::optional<int> ResumeController::resumeAt(const WorkbenchSession &session, const QString &lastKey)
{
    const int last = session.dataset()->indexOf(lastKey);
    if (last < 0)
        return std::nullopt;
    const std::optional<Annotation> label = session.annotation(last);
    if (label && isFinished(label->status))
        return std::nullopt;
    return last;
}

void ResumeController::resume()
{
    const WorkbenchSession *s = m_controller->session();
    if (!s || m_queue->currentTrajectory() >= 0)
        return;
    if (const std::optional<int> last = resumeAt(*s, WorkbenchSettings::lastTrajectory(s->fingerprint()).get())) {
        m_queue->selectTrajectory(*last);
        m_followTop = false;
        return;
    }
    if (!m_queue->selectFirstUnfinished())
        m_queue->selectNext();
    m_followTop = true;
}

void ResumeController::modelAdopted()
{
    if (!m_followTop)
        return;
    if (!m_queue->selectFirstUnfinished())
        m_queue->selectTrajectory(m_queue->proxy()->index(0, 0).data(QueueModel::IndexRole).toInt());
    m_followTop = false;
}

} // namespace failurespot
