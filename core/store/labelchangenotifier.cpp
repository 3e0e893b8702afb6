#include "labelchangenotifier.h"

#include "labelstore.h"
#include "storebackend.h"

namespace failurespot {

LabelChangeNotifier::LabelChangeNotifier(const QString &location, int pollIntervalMs, QObject *parent)
    : QObject(parent)
    , m_store(std::make_unique<LabelStore>(location, 2000))
    , m_server(m_store->backend().kind() == StoreBackend::Postgres)
{
    // What exists now is not news: only later events are reported.
    for (const QString &fingerprint : m_store->datasets())
        m_seen[fingerprint] = m_store->latestEventId(fingerprint);
    m_seenTaxonomy = m_store->latestTaxonomyEventId();
    if (m_server)
        subscribe();
    m_timer.setInterval(std::max(10, pollIntervalMs));
    connect(&m_timer, &QTimer::timeout, this, &LabelChangeNotifier::poll);
    m_timer.start();
}

LabelChangeNotifier::~LabelChangeNotifier() = default;

void LabelChangeNotifier::subscribe()
{
    QSqlDatabase db = m_store->connection();
    QSqlDriver *driver = db.driver();
    const QString channel = StoreBackend::notificationChannel();
    m_listening = driver && (driver->subscribedToNotifications().contains(channel) || driver->subscribeToNotification(channel));
    if (m_listening)
        // Unique: a reconnect keeps the driver object, and subscribe() runs again.
        connect(driver, &QSqlDriver::notification, this, &LabelChangeNotifier::onNotification, Qt::UniqueConnection);
}

void LabelChangeNotifier::onNotification(const QString &name, QSqlDriver::NotificationSource, const QVariant &payload)
{
    if (name != StoreBackend::notificationChannel())
        return;
    try {
        if (payload.toString() == TaxonomyStore::notificationPayload())
            reportTaxonomyChange();
        else
            reportNewEvents(payload.toString());
    } catch (const StoreError &) {
        // The server went away between NOTIFY and this read; the next poll catches up.
    }
}

void LabelChangeNotifier::poll()
{
    try {
        reportNewEvents();
        reportTaxonomyChange();
        if (!m_server)
            return;
        // A reconnect (after a restart) opened a new session that listens to nothing.
        QSqlDatabase db = m_store->connection();
        if (!db.driver() || !db.driver()->subscribedToNotifications().contains(StoreBackend::notificationChannel()))
            subscribe();
    } catch (const StoreError &) {
        // The database is unreachable for now (server restarting, file being moved): keep
        // polling, and report the changes once it is back.
    }
}

void LabelChangeNotifier::reportNewEvents(const QString &onlyFingerprint)
{
    const QStringList fingerprints = onlyFingerprint.isEmpty() ? m_store->datasets() : QStringList{onlyFingerprint};
    for (const QString &fingerprint : fingerprints) {
        const qint64 latest = m_store->latestEventId(fingerprint);
        qint64 &seen = m_seen[fingerprint];
        if (latest > seen) {
            seen = latest;
            Q_EMIT changed(fingerprint);
        }
    }
}

void LabelChangeNotifier::reportTaxonomyChange()
{
    const qint64 latest = m_store->latestTaxonomyEventId();
    if (latest > m_seenTaxonomy) {
        m_seenTaxonomy = latest;
        Q_EMIT taxonomyChanged();
    }
}

} // namespace failurespot
