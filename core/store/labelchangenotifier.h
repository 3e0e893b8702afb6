#pragma once

#include <QObject>
#include <QSqlDriver>
#include <QString>
#include <QTimer>

#include <map>
#include <memory>

namespace failurespot {

class LabelStore;

// Tells the workbench that another client changed the labels of a dataset, so it re-reads
// (LabelStore::eventsSince) instead of polling the tables itself. On PostgreSQL every save, undo
// and redo sends NOTIFY failurespot_labels with the fingerprint inside its transaction; this
// listens on a connection of its own (QSqlDriver::subscribeToNotification), so a change arrives
// when it commits. SQLite has no notifications: every `pollIntervalMs` it compares each
// dataset's latestEventId with the last one it saw. On PostgreSQL the same check runs at that
// interval as a safety net: it re-subscribes after a server restart (which drops the listening
// connection) and reports what changed while nobody was listening.
//
// Lives in, and delivers to, the thread that created it (it needs that thread's event loop).
// The notifier's own process's saves are reported too; a listener that does not want its own
// echo compares the events' annotator. A store it cannot open throws StoreError from here.
class LabelChangeNotifier : public QObject
{
    Q_OBJECT

public:
    explicit LabelChangeNotifier(const QString &location, int pollIntervalMs = 2000, QObject *parent = nullptr);
    ~LabelChangeNotifier() override;

    bool usesServerNotifications() const { return m_listening; }

Q_SIGNALS:
    void changed(const QString &fingerprint);
    // The failure-mode taxonomy changed (a mode added, renamed, retired or restored, by an edit
    // or an import); it belongs to the database, not to a dataset.
    void taxonomyChanged();

private:
    void poll();
    void subscribe();
    void onNotification(const QString &name, QSqlDriver::NotificationSource source, const QVariant &payload);
    // Emits changed for every dataset whose newest event is past the last one reported.
    void reportNewEvents(const QString &onlyFingerprint = {});
    void reportTaxonomyChange();

    std::unique_ptr<LabelStore> m_store;
    QTimer m_timer;
    bool m_server = false;
    bool m_listening = false;
    std::map<QString, qint64> m_seen; // fingerprint -> newest event id reported
    qint64 m_seenTaxonomy = 0;        // newest taxonomy event id reported
};

} // namespace failurespot
