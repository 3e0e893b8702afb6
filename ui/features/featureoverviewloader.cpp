#include "featureoverviewloader.h"

#include "data/dataerror.h"
#include "data/rolloutdataset.h"

#include <QPromise>
#include <QtConcurrent>

#include <exception>

namespace failurespot {

namespace {

// Overviews are small (k scores and the signals per timestamp); a handful covers switching
// back and forth between the datasets of a session.
constexpr size_t kCachedDatasets = 4;

} // namespace

FeatureOverviewLoader::FeatureOverviewLoader(QObject *parent)
    : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<Result>::finished, this, &FeatureOverviewLoader::finish);
    connect(&m_watcher, &QFutureWatcher<Result>::progressValueChanged, this,
            [this](int value) { Q_EMIT progress(value, m_watcher.progressMaximum()); });
}

FeatureOverviewLoader::~FeatureOverviewLoader()
{
    m_watcher.cancel();
    m_watcher.waitForFinished();
}

void FeatureOverviewLoader::setDataset(std::shared_ptr<const RolloutDataset> dataset, const QString &fingerprint,
                                       const FeatureOverviewOptions &options)
{
    if (fingerprint == m_fingerprint && (m_overview || m_watcher.isRunning()))
        return;
    m_watcher.cancel(); // the previous dataset's fit, if any: its result is not wanted any more
    m_fingerprint = fingerprint;
    m_overview.reset();
    m_error.clear();
    for (const auto &[key, overview] : m_cache)
        if (key == fingerprint) {
            m_overview = overview;
            Q_EMIT ready(m_overview);
            return;
        }
    ++m_fits;
    m_watcher.setFuture(QtConcurrent::run([dataset = std::move(dataset), options](QPromise<Result> &promise) {
        Result result;
        promise.setProgressRange(0, dataset->size());
        try {
            result.overview = std::make_shared<const FeatureOverview>(
                buildFeatureOverview(*dataset, options, [&promise](long long done, long long, const QString &) {
                    promise.setProgressValue(int(done));
                    return !promise.isCanceled();
                }));
        } catch (const Cancelled &) {
            return;
        } catch (const std::exception &e) {
            result.error = QString::fromUtf8(e.what());
        }
        promise.addResult(std::move(result));
    }));
}

void FeatureOverviewLoader::clear()
{
    m_watcher.cancel();
    m_fingerprint.clear();
    m_overview.reset();
    m_error.clear();
}

void FeatureOverviewLoader::finish()
{
    const QFuture<Result> future = m_watcher.future();
    if (future.isCanceled() || future.resultCount() == 0)
        return;
    const Result result = future.result();
    if (!result.overview) {
        m_error = result.error;
        Q_EMIT failed(m_error);
        return;
    }
    m_overview = result.overview;
    m_cache.emplace_back(m_fingerprint, m_overview);
    if (m_cache.size() > kCachedDatasets)
        m_cache.pop_front();
    Q_EMIT ready(m_overview);
}

} // namespace failurespot
