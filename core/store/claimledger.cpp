#include "claimledger.h"

#include "annotation.h"
#include "sqlitesupport.h"

#include <QSet>
#include <QSqlQuery>

#include <algorithm>

namespace failurespot {

using namespace sql;

namespace {

// Keys per IN (...) list: far below either engine's limit on bound values.
constexpr qsizetype kChunk = 200;

QString marks(qsizetype n)
{
    QStringList m;
    for (qsizetype k = 0; k < n; ++k)
        m << QStringLiteral("?");
    return m.join(QStringLiteral(", "));
}

} // namespace

ClaimLedger::ClaimLedger(QSqlDatabase &db, const StoreBackend &backend, const QString &database)
    : m_db(db)
    , m_backend(backend)
    , m_database(database)
{
}

QString ClaimLedger::now() const
{
    return m_backend.currentTime(m_db, m_database);
}

std::map<QString, ClaimLedger::Occupancy> ClaimLedger::occupancy(qint64 datasetId, const QStringList &keys, const QString &now) const
{
    std::map<QString, Occupancy> out;
    for (qsizetype first = 0; first < keys.size(); first += kChunk) {
        const QStringList chunk = keys.mid(first, kChunk);
        const auto query = [&](const QString &sql, bool withNow) {
            QSqlQuery q(m_db);
            q.setForwardOnly(true);
            if (!q.prepare(sql))
                throw failure(m_db, q, m_database, QString());
            q.addBindValue(datasetId);
            for (const QString &key : chunk)
                q.addBindValue(key);
            if (withNow)
                q.addBindValue(now);
            if (!q.exec())
                throw failure(m_db, q, m_database, QString());
            return q;
        };
        QSqlQuery ids = query(QStringLiteral("SELECT t.trajectory_key, t.id FROM trajectories t WHERE t.dataset_id = ? AND t.trajectory_key IN (%1)")
                                  .arg(marks(chunk.size())),
                              false);
        while (ids.next())
            out[ids.value(0).toString()].trajectoryId = ids.value(1).toLongLong();
        QSqlQuery labels = query(QStringLiteral("SELECT t.trajectory_key, a.annotator, a.status FROM annotations a JOIN trajectories t ON t.id = a.trajectory_id "
                                                "WHERE t.dataset_id = ? AND t.trajectory_key IN (%1)")
                                     .arg(marks(chunk.size())),
                                 false);
        while (labels.next()) {
            Occupancy &o = out[labels.value(0).toString()];
            const AnnotationStatus status = parseStatus(labels.value(2).toString()).value_or(AnnotationStatus::Unlabeled);
            if (status != AnnotationStatus::Unlabeled)
                o.started << labels.value(1).toString();
            if (isFinished(status))
                o.finished << labels.value(1).toString();
        }
        QSqlQuery leases = query(QStringLiteral("SELECT t.trajectory_key, c.annotator, c.claimed_at, c.expires_at FROM claims c "
                                                "JOIN trajectories t ON t.id = c.trajectory_id WHERE t.dataset_id = ? AND t.trajectory_key IN (%1) "
                                                "AND c.expires_at > ? ORDER BY c.expires_at, c.annotator")
                                     .arg(marks(chunk.size())),
                                 true);
        while (leases.next())
            out[leases.value(0).toString()].live.push_back(
                Claim{leases.value(0).toString(), leases.value(1).toString(), parseTime(leases.value(2)), parseTime(leases.value(3))});
    }
    return out;
}

double ClaimLedger::agreementFraction(qint64 datasetId) const
{
    QSqlQuery q = run(m_db, QStringLiteral("SELECT agreement_fraction FROM datasets WHERE id = ?"), {datasetId}, m_database);
    return q.next() ? q.value(0).toDouble() : kDefaultAgreementFraction;
}

ClaimResult ClaimLedger::judge(const QString &key, const QString &annotator, const Occupancy &occupancy, double fraction)
{
    ClaimResult r;
    r.trajectory = key;
    r.capacity = inAgreementOverlap(key, fraction) ? 2 : 1;
    QSet<QString> occupants;
    for (const QString &who : occupancy.finished) {
        if (who != annotator) {
            r.finishedBy << who;
            occupants.insert(who);
        }
    }
    for (const Claim &c : occupancy.live) {
        if (c.annotator != annotator) {
            r.others.push_back(c);
            occupants.insert(c.annotator);
        }
    }
    r.granted = occupants.size() < r.capacity;
    return r;
}

ClaimResult ClaimLedger::claim(qint64 datasetId, const QString &key, const QString &annotator, int leaseSeconds)
{
    const QString at = now();
    // Expired leases are dead weight for every later read; the writer lock is held anyway.
    run(m_db, QStringLiteral("DELETE FROM claims WHERE expires_at <= ?"), {at}, m_database, key);
    const std::map<QString, Occupancy> found = occupancy(datasetId, {key}, at);
    const auto it = found.find(key);
    if (it == found.end() || it->second.trajectoryId == 0)
        throw StoreError(StoreError::NotFound, m_database, key, QStringLiteral("trajectory"),
                         QStringLiteral("no trajectory %1 in this dataset").arg(key));
    ClaimResult r = judge(key, annotator, it->second, agreementFraction(datasetId));
    if (r.granted)
        grant(r, it->second.trajectoryId, annotator, at, leaseSeconds);
    return r;
}

std::optional<ClaimResult> ClaimLedger::claimFirst(qint64 datasetId, const QStringList &keys, const QString &annotator, int leaseSeconds)
{
    const QString at = now();
    run(m_db, QStringLiteral("DELETE FROM claims WHERE expires_at <= ?"), {at}, m_database);
    const std::map<QString, Occupancy> found = occupancy(datasetId, keys, at);
    const double fraction = agreementFraction(datasetId);
    for (const QString &key : keys) {
        const auto it = found.find(key);
        if (it == found.end() || it->second.trajectoryId == 0 || it->second.started.contains(annotator))
            continue;
        ClaimResult r = judge(key, annotator, it->second, fraction);
        if (r.granted) {
            grant(r, it->second.trajectoryId, annotator, at, leaseSeconds);
            return r;
        }
    }
    return std::nullopt;
}

void ClaimLedger::grant(ClaimResult &r, qint64 trajectoryId, const QString &annotator, const QString &at, int leaseSeconds)
{
    const QString until = parseTime(at).addSecs(std::max(1, leaseSeconds)).toString(Qt::ISODateWithMs);
    // Renewal keeps claimed_at: how long someone has been on a trajectory stays visible.
    QSqlQuery q = run(m_db,
                      QStringLiteral("INSERT INTO claims (trajectory_id, annotator, claimed_at, expires_at) VALUES (?, ?, ?, ?) "
                                     "ON CONFLICT (trajectory_id, annotator) DO UPDATE SET expires_at = excluded.expires_at RETURNING claimed_at"),
                      {trajectoryId, annotator, at, until}, m_database, r.trajectory);
    r.since = q.next() ? parseTime(q.value(0)) : parseTime(at);
    q.finish(); // an unfinished statement would keep SQLite from committing
    r.until = parseTime(until);
}

bool ClaimLedger::release(qint64 datasetId, const QString &key, const QString &annotator)
{
    QSqlQuery q = run(m_db,
                      QStringLiteral("DELETE FROM claims WHERE annotator = ? AND trajectory_id IN "
                                     "(SELECT id FROM trajectories WHERE dataset_id = ? AND trajectory_key = ?)"),
                      {annotator, datasetId, key}, m_database, key);
    return q.numRowsAffected() > 0;
}

std::vector<Claim> ClaimLedger::live(qint64 datasetId) const
{
    return rowsOf(run(m_db,
                      QStringLiteral("SELECT t.trajectory_key, c.annotator, c.claimed_at, c.expires_at FROM claims c "
                                     "JOIN trajectories t ON t.id = c.trajectory_id WHERE t.dataset_id = ? AND c.expires_at > ? "
                                     "ORDER BY t.id, c.annotator"),
                      {datasetId, now()}, m_database),
                  [](const QSqlQuery &q) {
                      return Claim{q.value(0).toString(), q.value(1).toString(), parseTime(q.value(2)), parseTime(q.value(3))};
                  });
}

} // namespace failurespot
