#pragma once

#include "data/featureoverview.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <deque>
#include <memory>
#include <utility>

namespace failurespot {

class RolloutDataset;

// Fits a dataset's feature overview (buildFeatureOverview: every trajectory read, the
// components fitted once on a sample) on a pool thread, and keeps the last few by dataset
// fingerprint, so reopening a dataset shows the same axes at once. Lives on the GUI thread;
// the job gets the dataset by value and reports through the future, never through `this`.
class FeatureOverviewLoader : public QObject
{
    Q_OBJECT

public:
    explicit FeatureOverviewLoader(QObject *parent = nullptr);
    // Cancels a running fit and waits for it (it stops at the next trajectory it reads).
    ~FeatureOverviewLoader() override;

    // The overview of this dataset: from the cache (ready() is emitted before this returns),
    // or fitted in the background. A fit for another dataset still running is cancelled.
    void setDataset(std::shared_ptr<const RolloutDataset> dataset, const QString &fingerprint,
                    const FeatureOverviewOptions &options = {});
    // Forgets the current dataset (another one was opened and does not need its overview yet):
    // a running fit is cancelled and reports nothing.
    void clear();
    // Null while fitting, after an error and before setDataset.
    std::shared_ptr<const FeatureOverview> overview() const { return m_overview; }
    bool isRunning() const { return m_watcher.isRunning(); }
    const QString &error() const { return m_error; }
    // How many fits ran (not served from the cache): what a test of the cache counts.
    int fitCount() const { return m_fits; }

Q_SIGNALS:
    void progress(int done, int total);
    void ready(std::shared_ptr<const failurespot::FeatureOverview> overview);
    void failed(const QString &message);

private:
    struct Result
    {
        std::shared_ptr<const FeatureOverview> overview;
        QString error;
    };
    void finish();

    QFutureWatcher<Result> m_watcher;
    QString m_fingerprint;  // what the running or finished fit is for
    std::shared_ptr<const FeatureOverview> m_overview;
    QString m_error;
    std::deque<std::pair<QString, std::shared_ptr<const FeatureOverview>>> m_cache; // newest last
    int m_fits = 0;
};

} // namespace failurespot
