#include "schemamigrator.h"

#include "sqlitesupport.h"
#include "storebackend.h"
#include "storeerror.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>

namespace failurespot {

namespace {

QStringList migrationFiles()
{
    QStringList files = QDir(QStringLiteral(":/failurespot/schema")).entryList({QStringLiteral("*.sql")}, QDir::Files, QDir::Name);
    return files;
}

// Statements end with ';' at the end of a line, except inside a $$-quoted body (a PL/pgSQL
// function or DO block of a .pgsql step), whose own ';' belong to it.
QStringList statements(const QString &sql)
{
    QStringList out;
    QString current;
    bool inBody = false;
    for (const QString &line : sql.split(u'\n')) {
        const QString trimmed = line.trimmed();
        if (trimmed.startsWith(QLatin1String("--")) || trimmed.isEmpty())
            continue;
        current += line + u'\n';
        if (line.count(QLatin1String("$$")) % 2 == 1)
            inBody = !inBody;
        if (!inBody && trimmed.endsWith(u';')) {
            out << current.trimmed();
            current.clear();
        }
    }
    if (!current.trimmed().isEmpty())
        out << current.trimmed();
    return out;
}

} // namespace

int SchemaMigrator::latestVersion()
{
    return int(migrationFiles().size());
}

int SchemaMigrator::currentVersion(QSqlDatabase &db)
{
    if (!db.tables().contains(QStringLiteral("schema_version")))
        return 0;
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("SELECT MAX(version) FROM schema_version"))) {
        // A login with no role in a team database may not even read (docs/label-store.md).
        if (q.lastError().nativeErrorCode() == QLatin1String("42501"))
            throw StoreError(StoreError::Permission, StoreBackend::forConnection(db).location(), QString(), QStringLiteral("schema_version"),
                             QStringLiteral("login %1 holds no role in this label database, so the server refuses it even reads; "
                                            "an admin grants one (failurespot-cli labels roles DB --grant %1 annotator)")
                                 .arg(db.userName().isEmpty() ? QStringLiteral("(yours)") : db.userName()));
        return 0;
    }
    if (!q.next())
        return 0;
    return q.value(0).toInt();
}

void SchemaMigrator::migrate(QSqlDatabase &db, const QString &label, int target)
{
    const QStringList files = migrationFiles();
    const StoreBackend backend = StoreBackend::forConnection(db);
    const auto guard = [&](int version) {
        if (version > files.size())
            throw StoreError(StoreError::Schema, label, QString(), QStringLiteral("schema_version"),
                             QStringLiteral("the database has schema version %1, newer than this build's %2; "
                                            "use a newer FailureSpot").arg(version).arg(files.size()));
    };
    guard(currentVersion(db));
    while (currentVersion(db) < target) {
        // Under the writer lock, and the version read again: another process opening the same
        // new database may have applied this step while we waited.
        backend.beginWrite(db, label);
        const int version = currentVersion(db);
        guard(version);
        if (version >= target) {
            StoreBackend::commit(db, label);
            break;
        }
        const QString name = files[version];
        QFile file(QStringLiteral(":/failurespot/schema/") + name);
        if (!file.open(QIODevice::ReadOnly)) {
            StoreBackend::rollback(db);
            throw StoreError(StoreError::Schema, label, QString(), name, QStringLiteral("migration missing from the build"));
        }
        QStringList steps;
        try {
            steps = statements(backend.dialect(QString::fromUtf8(file.readAll()), name));
            // A server's part of the step (roles, grants, triggers: what a SQLite file, being
            // single-user, has no use for) follows in the same transaction.
            QFile serverPart(QStringLiteral(":/failurespot/schema/") + QFileInfo(name).completeBaseName() + QStringLiteral(".pgsql"));
            if (backend.kind() == StoreBackend::Postgres && serverPart.open(QIODevice::ReadOnly))
                steps += statements(QString::fromUtf8(serverPart.readAll()));
        } catch (const StoreError &) {
            StoreBackend::rollback(db);
            throw;
        }
        if (version == 0)
            steps.prepend(QStringLiteral("CREATE TABLE schema_version (version INTEGER NOT NULL, applied_at TEXT NOT NULL)"));
        QSqlQuery q(db);
        for (const QString &statement : steps) {
            if (!q.exec(statement)) {
                const QSqlError error = q.lastError();
                StoreBackend::rollback(db);
                // The server's refusal (roles, docs/label-store.md): only an admin migrates.
                if (error.nativeErrorCode() == QLatin1String("42501"))
                    throw StoreError(StoreError::Permission, label, QString(), name,
                                     QStringLiteral("migration to version %1 refused by the server, nothing changed: only the database's "
                                                    "admin may migrate it (failurespot-cli labels roles DB --list, run by an admin, "
                                                    "applies it): %2")
                                         .arg(version + 1)
                                         .arg(error.databaseText().trimmed()));
                throw StoreError(StoreError::Schema, label, QString(), name,
                                 QStringLiteral("migration to version %1 failed and was rolled back: %2").arg(version + 1).arg(error.text()));
            }
        }
        // The time is bound, not SQL: datetime('now') and now() are each one engine's.
        try {
            sql::run(db, QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)"), {version + 1, sql::now()},
                     label, QString());
            StoreBackend::commit(db, label);
        } catch (const StoreError &e) {
            StoreBackend::rollback(db);
            throw StoreError(e.kind() == StoreError::Permission ? StoreError::Permission : StoreError::Schema, label, QString(), name,
                             e.text());
        }
    }
}

} // namespace failurespot
