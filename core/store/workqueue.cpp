#include "workqueue.h"

#include "claimledger.h"
#include "labelstore.h"
#include "sqlitesupport.h"

namespace failurespot {

namespace {

// Keys looked up per unlocked read: the head of a ranked list is usually claimed by others.
constexpr qsizetype kSearchChunk = 32;

} // namespace

WorkQueue::WorkQueue(LabelStore &store)
    : m_store(store)
{
}

ClaimResult WorkQueue::claim(const QString &fingerprint, const QString &trajectory, const QString &annotator, int leaseSeconds)
{
    const qint64 dataset = m_store.datasetId(fingerprint);
    ClaimResult result;
    m_store.inWriteTransaction(trajectory, [&](QSqlDatabase &db) {
        result = ClaimLedger(db, m_store.m_backend, m_store.m_path).claim(dataset, trajectory, annotator, leaseSeconds);
    });
    return result;
}

bool WorkQueue::release(const QString &fingerprint, const QString &trajectory, const QString &annotator)
{
    const qint64 dataset = m_store.datasetId(fingerprint);
    bool released = false;
    m_store.inWriteTransaction(trajectory, [&](QSqlDatabase &db) {
        released = ClaimLedger(db, m_store.m_backend, m_store.m_path).release(dataset, trajectory, annotator);
    });
    return released;
}

std::vector<Claim> WorkQueue::claims(const QString &fingerprint)
{
    const qint64 dataset = m_store.datasetId(fingerprint);
    QSqlDatabase db = m_store.connection();
    return ClaimLedger(db, m_store.m_backend, m_store.m_path).live(dataset);
}

void WorkQueue::setAgreementFraction(const QString &fingerprint, double fraction)
{
    if (!(fraction >= 0.0 && fraction <= 1.0))
        throw StoreError(StoreError::Validation, m_store.m_path, QString(), QStringLiteral("agreement_fraction"),
                         QStringLiteral("the agreement fraction must be within [0, 1], not %1").arg(fraction));
    const qint64 dataset = m_store.datasetId(fingerprint);
    m_store.inWriteTransaction(QString(), [&](QSqlDatabase &db) {
        sql::run(db, QStringLiteral("UPDATE datasets SET agreement_fraction = ? WHERE id = ?"), {fraction, dataset}, m_store.m_path);
    });
}

double WorkQueue::agreementFraction(const QString &fingerprint)
{
    const qint64 dataset = m_store.datasetId(fingerprint);
    QSqlDatabase db = m_store.connection();
    return ClaimLedger(db, m_store.m_backend, m_store.m_path).agreementFraction(dataset);
}

QSet<QString> WorkQueue::closedKeys(const QString &fingerprint, const QString &annotator)
{
    qint64 seen = 0;
    {
        std::lock_guard lock(m_mutex);
        seen = m_closed[{fingerprint, annotator}].seenEvent;
    }
    if (seen < 0) {
        // Nothing is remembered yet, so no event can reopen anything: start from the newest
        // (read before the search, so a change during it is seen next time).
        const qint64 latest = m_store.latestEventId(fingerprint);
        std::lock_guard lock(m_mutex);
        Closed &closed = m_closed[{fingerprint, annotator}];
        closed.seenEvent = std::max(closed.seenEvent, latest);
        return closed.keys;
    }
    // An undo, a redo or a changed status can reopen a trajectory; every change is an event,
    // and events are numbered in commit order (one writer at a time), so none is missed.
    const std::vector<StoreEvent> events = m_store.eventsSince(fingerprint, seen);
    std::lock_guard lock(m_mutex);
    Closed &closed = m_closed[{fingerprint, annotator}];
    for (const StoreEvent &e : events) {
        closed.keys.remove(e.trajectory);
        closed.seenEvent = std::max(closed.seenEvent, e.id);
    }
    return closed.keys;
}

void WorkQueue::close(const QString &fingerprint, const QString &annotator, const QSet<QString> &keys)
{
    std::lock_guard lock(m_mutex);
    m_closed[{fingerprint, annotator}].keys.unite(keys);
}

std::optional<Claim> WorkQueue::next(const QString &fingerprint, const QString &annotator, const QStringList &rankedKeys, int leaseSeconds)
{
    const qint64 dataset = m_store.datasetId(fingerprint);
    const QSet<QString> closed = closedKeys(fingerprint, annotator);
    QSqlDatabase db = m_store.connection();
    ClaimLedger ledger(db, m_store.m_backend, m_store.m_path);
    const double fraction = ledger.agreementFraction(dataset);
    qsizetype position = 0;
    while (position < rankedKeys.size()) {
        QStringList chunk;
        for (; position < rankedKeys.size() && chunk.size() < kSearchChunk; ++position)
            if (!closed.contains(rankedKeys[position]))
                chunk << rankedKeys[position];
        if (chunk.isEmpty())
            break;
        const std::map<QString, ClaimLedger::Occupancy> found = ledger.occupancy(dataset, chunk, ledger.now());
        QSet<QString> nowClosed;
        QStringList open;
        for (const QString &key : chunk) {
            const auto it = found.find(key);
            if (it == found.end() || it->second.trajectoryId == 0 || it->second.started.contains(annotator)) {
                nowClosed.insert(key); // unknown to the dataset, or already done by this annotator
                continue;
            }
            const ClaimResult seen = ClaimLedger::judge(key, annotator, it->second, fraction);
            if (seen.granted)
                open << key;
            else if (seen.finishedBy.size() >= seen.capacity)
                nowClosed.insert(key);
        }
        close(fingerprint, annotator, nowClosed);
        if (open.isEmpty())
            continue;
        // Others may have taken some since the read. One transaction claims the first still
        // open: clients racing for the head of the same list each try once, not once per key.
        std::optional<ClaimResult> r;
        m_store.inWriteTransaction(QString(), [&](QSqlDatabase &locked) {
            r = ClaimLedger(locked, m_store.m_backend, m_store.m_path).claimFirst(dataset, open, annotator, leaseSeconds);
        });
        if (r)
            return Claim{r->trajectory, annotator, r->since, r->until};
    }
    return std::nullopt;
}

} // namespace failurespot
