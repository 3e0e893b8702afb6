#pragma once

#include "active/roundmodel.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <memory>
#include <optional>

namespace failurespot {

class RetrainingWorker;
class RolloutDataset;

// Owns the training thread. start() while a run is going queues the newest request (labels
// keep coming in) and runs it when the current one ends; cancel() sets an atomic the trainer
// checks between batches, so it takes effect without waiting in any event queue.
class RetrainingController : public QObject
{
    Q_OBJECT

public:
    explicit RetrainingController(QObject *parent = nullptr);
    ~RetrainingController() override;

    // Trained models are saved into `saveDirectory` on the worker thread.
    void start(std::shared_ptr<const RolloutDataset> dataset, const AuditSet &audit,
               const RoundRequest &request, const QString &saveDirectory);
    void cancel();
    // Forget the current run (another dataset was opened): its result will not be reported.
    void abandon();
    bool isRunning() const { return m_running; }

Q_SIGNALS:
    void started(bool scoreOnly);
    void progress(failurespot::TrainingPhase phase, int epoch, int epochs, double validation);
    void finished(std::shared_ptr<const failurespot::RoundModel> model, bool scoreOnly);
    void failed(const QString &message);
    void cancelled();

private:
    struct Job
    {
        std::shared_ptr<const RolloutDataset> dataset;
        AuditSet audit;
        RoundRequest request;
        QString saveDirectory;
    };
    void launch(Job job);
    void launchPending();

    QThread m_thread;
    RetrainingWorker *m_worker = nullptr; // lives on m_thread, deleted when it finishes
    std::shared_ptr<std::atomic<bool>> m_cancel; // the running job's flag
    quint64 m_job = 0;
    bool m_running = false;
    bool m_scoreOnly = false;
    std::optional<Job> m_pending;
};

} // namespace failurespot
