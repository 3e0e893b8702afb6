#pragma once

#include "active/roundmodel.h"

#include <QObject>

#include <atomic>
#include <memory>

namespace failurespot {

struct DatasetArrays;
class RolloutDataset;

// Trains and scores on its own thread (moved there by RetrainingController). Keeps the stacked
// features of the last dataset so a retrain after a few labels does not reload the file. Every
// result, progress report and error goes back by signal; nothing here touches a widget.
class RetrainingWorker : public QObject
{
    Q_OBJECT

public:
    RetrainingWorker();
    ~RetrainingWorker() override;

    // Runs on the worker thread (invoked by queued call).
    // `cancel` belongs to this job alone, so a cancelled job never un-cancels by a later start.
    // With `saveDirectory`, a trained model's files are written there before it is reported.
    void run(quint64 job, std::shared_ptr<const std::atomic<bool>> cancel, std::shared_ptr<const RolloutDataset> dataset,
             AuditSet audit, RoundRequest request, QString saveDirectory);

Q_SIGNALS:
    void progress(quint64 job, failurespot::TrainingPhase phase, int epoch, int epochs, double validation);
    // A model on the way (the weak-pretrained one before fine-tuning): the job goes on.
    void intermediate(quint64 job, std::shared_ptr<const failurespot::RoundModel> model);
    void finished(quint64 job, std::shared_ptr<const failurespot::RoundModel> model);
    void failed(quint64 job, const QString &message);
    void cancelled(quint64 job);

private:
    // Trains (or scores) one request and saves a trained model's files.
    std::shared_ptr<RoundModel> train(quint64 job, const std::atomic<bool> &cancel, const AuditSet &audit,
                                          const RoundRequest &request, const QString &saveDirectory);

    std::shared_ptr<const RolloutDataset> m_loadedFor;
    std::unique_ptr<DatasetArrays> m_data;
};

} // namespace failurespot
