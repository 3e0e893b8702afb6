#pragma once

#include "failuretaxonomy.h"

#include <QDateTime>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QString>

#include <vector>

namespace failurespot {

// One change of the taxonomy, from the append-only mode_events table.
struct TaxonomyEvent
{
    qint64 id = 0;
    QString mode;                 // the mode id
    QString author;
    QString kind;                 // "add", "rename", "retire", "restore"
    QJsonObject before, after;    // empty before = the mode was new
    QDateTime at;
};

// The failure_modes and mode_events tables of one connection (schema version 4). Reads work
// anywhere; the changes must run inside the caller's write transaction (LabelStore's), so a
// mode and its event row land together, and a mode added by an import lands with its labels.
// Each change re-reads the taxonomy under the writer lock, so two clients adding the same name
// at once get one mode and one clear error. Errors are StoreError(Validation or NotFound)
// naming the database and the field "failure_mode".
class TaxonomyStore
{
public:
    TaxonomyStore(QSqlDatabase &db, const QString &database);

    FailureTaxonomy read();
    ModeDefinition add(ModeDefinition mode, const QString &author);
    ModeDefinition rename(const QString &id, const QString &name, const QString &author);
    ModeDefinition setRetired(const QString &id, bool retired, const QString &author);
    std::vector<TaxonomyEvent> events(qint64 afterId = 0);
    qint64 latestEventId();

    // The NOTIFY payload of a taxonomy change; label changes carry a dataset fingerprint.
    static QString notificationPayload() { return QStringLiteral("#taxonomy"); }

private:
    const ModeDefinition &existing(const FailureTaxonomy &taxonomy, const QString &id) const;
    void record(const QString &kind, const QString &author, const ModeDefinition *before, const ModeDefinition &after);

    QSqlDatabase &m_db;
    QString m_database;
};

} // namespace failurespot
