#pragma once

#include "storebackend.h"
#include "workassignment.h"

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

#include <map>
#include <optional>
#include <vector>

namespace failurespot {

// The SQL of work assignment, for LabelStore only: reads of who occupies a trajectory and, inside
// the caller's write transaction (the writer lock makes check-then-claim atomic), the leases.
class ClaimLedger
{
public:
    // Who takes the places of one trajectory now.
    struct Occupancy
    {
        qint64 trajectoryId = 0;
        QStringList finished;        // annotators with a finished label (see isFinished)
        QStringList started;         // annotators with any label that is not "unlabeled"
        std::vector<Claim> live;     // unexpired leases, the one ending first first
    };

    ClaimLedger(QSqlDatabase &db, const StoreBackend &backend, const QString &database);

    QString now() const;
    // For each of `keys` known in dataset `datasetId` (unknown keys are left out).
    std::map<QString, Occupancy> occupancy(qint64 datasetId, const QStringList &keys, const QString &now) const;
    double agreementFraction(qint64 datasetId) const;

    // Inside a write transaction. Grants (or renews) `annotator`'s lease when fewer other
    // annotators than the trajectory's capacity hold a lease or a finished label.
    ClaimResult claim(qint64 datasetId, const QString &key, const QString &annotator, int leaseSeconds);
    // The same for the first of `keys` that can be claimed; nullopt when none can.
    std::optional<ClaimResult> claimFirst(qint64 datasetId, const QStringList &keys, const QString &annotator, int leaseSeconds);
    bool release(qint64 datasetId, const QString &key, const QString &annotator);
    std::vector<Claim> live(qint64 datasetId) const;

    // The decision itself, shared with the unlocked search of nextForAnnotator.
    static ClaimResult judge(const QString &key, const QString &annotator, const Occupancy &occupancy, double fraction);

private:
    void grant(ClaimResult &r, qint64 trajectoryId, const QString &annotator, const QString &at, int leaseSeconds);

    QSqlDatabase &m_db;
    const StoreBackend &m_backend;
    QString m_database;
};

} // namespace failurespot
