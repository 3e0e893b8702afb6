#pragma once

#include <QObject>

#include <optional>

namespace failurespot {

class QueuePanel;
class WorkbenchController;
class WorkbenchSession;

// Which trajectory is on screen when a project opens and when its first model arrives. A
// returning annotator resumes where they were (remembered per dataset), if that label is
// unfinished; otherwise at the first unfinished trajectory, never on a finished label. Until
// the annotator picks a trajectory, the first model's ranking moves the selection to the top
// of the queue. Drives the queue panel, which tells the controller.
class ResumeController : public QObject
{
    Q_OBJECT

public:
    ResumeController(WorkbenchController *controller, QueuePanel *queue, QObject *parent = nullptr);

    // The trajectory named `lastKey` when this annotator's label of it is unfinished (or absent);
    // none for a finished one or a key the dataset does not have.
    static std::optional<int> resumeAt(const WorkbenchSession &session, const QString &lastKey);
    // True while the selection follows the queue's top (no choice of the annotator's yet).
    bool followsTop() const { return m_followTop; }

private:
    void resume();
    void modelAdopted();

    WorkbenchController *m_controller;
    QueuePanel *m_queue;
    bool m_followTop = false;
};

} // namespace failurespot
