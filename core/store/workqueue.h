#pragma once

#include "workassignment.h"

#include <QSet>
#include <QString>
#include <QStringList>

#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace failurespot {

class LabelStore;

// LabelStore's work assignment calls (claim ... nextForAnnotator), kept out of labelstore.cpp.
// nextForAnnotator searches without the writer lock and then claims under it (the claim checks
// again), so annotators looking for work do not queue behind each other's searches. The search
// remembers, per dataset and annotator, the trajectories that stay closed (the annotator has
// started them, or finished labels fill them) and reopens one when an event touches it, so a
// long ranked list whose head is done costs one set lookup per key, not a query.
class WorkQueue
{
public:
    explicit WorkQueue(LabelStore &store);

    ClaimResult claim(const QString &fingerprint, const QString &trajectory, const QString &annotator, int leaseSeconds);
    bool release(const QString &fingerprint, const QString &trajectory, const QString &annotator);
    std::vector<Claim> claims(const QString &fingerprint);
    void setAgreementFraction(const QString &fingerprint, double fraction);
    double agreementFraction(const QString &fingerprint);
    std::optional<Claim> next(const QString &fingerprint, const QString &annotator, const QStringList &rankedKeys, int leaseSeconds);

private:
    struct Closed
    {
        qint64 seenEvent = -1; // -1: not read yet
        QSet<QString> keys;
    };
    // The closed set, brought up to date with the events since it was last read.
    QSet<QString> closedKeys(const QString &fingerprint, const QString &annotator);
    void close(const QString &fingerprint, const QString &annotator, const QSet<QString> &keys);

    LabelStore &m_store;
    std::mutex m_mutex; // guards m_closed
    std::map<std::pair<QString, QString>, Closed> m_closed;
};

} // namespace failurespot
