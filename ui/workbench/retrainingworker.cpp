#include "retrainingworker.h"

#include "data/dataerror.h"
#include "data/progress.h"
#include "data/rolloutdataset.h"
#include "model/datasetarrays.h"

#include <QDateTime>
#include <QDir>
#include <QThread>

#include <omp.h>

#include <cmath>
#include <exception>

namespace failurespot {

RetrainingWorker::RetrainingWorker() = default;

RetrainingWorker::~RetrainingWorker() = default;

void RetrainingWorker::run(quint64 job, std::shared_ptr<const std::atomic<bool>> cancel,
                           std::shared_ptr<const RolloutDataset> dataset, AuditSet audit,
                           RoundRequest request, QString saveDirectory)
{
    // Leave a core to the GUI thread: the annotator keeps stepping frames while this trains.
    omp_set_num_threads(std::max(1, QThread::idealThreadCount() - 1));
    try {
        if (m_loadedFor != dataset) {
            m_data.reset();
            m_loadedFor.reset();
            auto data = std::make_unique<DatasetArrays>(loadDatasetArrays(
                *dataset, [&](long long done, long long total, const QString &) {
                    Q_EMIT progress(job, TrainingPhase::Loading, int(done), int(total), std::nan(""));
                    return !cancel->load();
                },
                // Without chunks or signals the loop starts from the trajectory labels instead.
                /*requireActionSignals=*/false));
            m_data = std::move(data);
            m_loadedFor = dataset;
        }
        if (!request.scoreOnly && !request.pretrained && !request.labels.empty()) {
            // With labels but no start model yet, the start model is a version of its own: the
            // learning curve then starts at zero labels.
            RoundRequest weakOnly = request;
            weakOnly.fineTune = false;
            weakOnly.intermediate = true;
            weakOnly.randomReference = false;
            std::shared_ptr<RoundModel> weak = train(job, *cancel, audit, weakOnly, saveDirectory);
            if (weak->cancelled)
                return Q_EMIT cancelled(job);
            Q_EMIT intermediate(job, weak);
            request.pretrained = weak->pretrained;
            request.pretrainedFile = weak->pretrainedFile;
        }
        std::shared_ptr<RoundModel> model = train(job, *cancel, audit, request, saveDirectory);
        if (model->cancelled)
            Q_EMIT cancelled(job);
        else
            Q_EMIT finished(job, std::move(model));
    } catch (const Cancelled &) {
        Q_EMIT cancelled(job);
    } catch (const DataError &e) {
        Q_EMIT failed(job, QString::fromUtf8(e.what()));
    } catch (const std::exception &e) {
        Q_EMIT failed(job, QStringLiteral("Training failed: %1").arg(QString::fromUtf8(e.what())));
    }
}

std::shared_ptr<RoundModel> RetrainingWorker::train(quint64 job, const std::atomic<bool> &cancel, const AuditSet &audit,
                                                        const RoundRequest &request, const QString &saveDirectory)
{
    auto model = std::make_shared<RoundModel>(trainRoundModel(
        *m_data, audit, request,
        [&](TrainingPhase phase, const TrainingProgress &p) {
            Q_EMIT progress(job, phase, p.epoch, p.epochs, p.validation);
            return !cancel.load();
        },
        &cancel));
    if (!model->cancelled && !request.scoreOnly && !saveDirectory.isEmpty()) {
        QDir().mkpath(saveDirectory);
        const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
        model->detectorFile = saveDirectory + QStringLiteral("/detector-%1.fsdet").arg(stamp);
        model->detector.save(model->detectorFile);
        if (request.pretrained) {
            model->pretrainedFile = request.pretrainedFile;
        } else {
            model->pretrainedFile = saveDirectory + QStringLiteral("/pretrained-%1.fsdet").arg(stamp);
            model->pretrained.save(model->pretrainedFile);
        }
    }
    return model;
}

} // namespace failurespot
