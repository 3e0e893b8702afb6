#include "retrainingcontroller.h"

#include "retrainingworker.h"

#include "queuedcall.h"

#include "data/rolloutdataset.h"

namespace failurespot {

RetrainingController::RetrainingController(QObject *parent) : QObject(parent), m_worker(new RetrainingWorker)
{
    m_thread.setObjectName(QStringLiteral("retraining"));
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &RetrainingWorker::progress, this, [this](quint64 job, TrainingPhase phase, int epoch, int epochs, double validation) {
        if (job == m_job)
            Q_EMIT progress(phase, epoch, epochs, validation);
    });
    connect(m_worker, &RetrainingWorker::finished, this, [this](quint64 job, std::shared_ptr<const RoundModel> model) {
        if (job != m_job)
            return;
        m_running = false;
        Q_EMIT finished(std::move(model), m_scoreOnly);
        launchPending();
    });
    connect(m_worker, &RetrainingWorker::intermediate, this, [this](quint64 job, std::shared_ptr<const RoundModel> model) {
        if (job == m_job)
            Q_EMIT finished(std::move(model), false);
    });
    connect(m_worker, &RetrainingWorker::failed, this, [this](quint64 job, const QString &message) {
        if (job != m_job)
            return;
        m_running = false;
        Q_EMIT failed(message);
        launchPending();
    });
    connect(m_worker, &RetrainingWorker::cancelled, this, [this](quint64 job) {
        if (job != m_job)
            return;
        m_pending.reset(); // a cancel means "stop training", not "skip to the next request"
        m_running = false;
        Q_EMIT cancelled();
    });
    // Training is the lowest-priority work on the machine; on Linux this is SCHED_IDLE, so the
    // GUI thread always gets the CPU when it needs it.
    m_thread.start(QThread::IdlePriority);
}

RetrainingController::~RetrainingController()
{
    if (m_cancel)
        *m_cancel = true;
    m_thread.quit();
    m_thread.wait();
}

void RetrainingController::start(std::shared_ptr<const RolloutDataset> dataset, const AuditSet &audit,
                                 const RoundRequest &request, const QString &saveDirectory)
{
    Job job{std::move(dataset), audit, request, saveDirectory};
    if (m_running) {
        m_pending = std::move(job);
        return;
    }
    launch(std::move(job));
}

void RetrainingController::launch(Job job)
{
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_running = true;
    m_scoreOnly = job.request.scoreOnly;
    const quint64 id = ++m_job;
    Q_EMIT started(m_scoreOnly);
    invokeQueued(m_worker, [worker = m_worker, id, cancel = m_cancel, job = std::move(job)]() mutable {
        worker->run(id, std::move(cancel), std::move(job.dataset), std::move(job.audit), std::move(job.request),
                    std::move(job.saveDirectory));
    });
}

void RetrainingController::launchPending()
{
    if (m_pending && !m_running) {
        Job next = std::move(*m_pending);
        m_pending.reset();
        launch(std::move(next));
    }
}

void RetrainingController::cancel()
{
    if (m_running && m_cancel)
        *m_cancel = true;
    m_pending.reset();
}

void RetrainingController::abandon()
{
    // The worker finishes (or notices the cancel) in its own time; its reports carry the old
    // job number and are ignored.
    cancel();
    ++m_job;
    m_running = false;
}

} // namespace failurespot
