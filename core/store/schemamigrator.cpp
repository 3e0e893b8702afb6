#include "schemamigrator.h"

#include "sqlitesupport.h"
#include "storebackend.h"
#include "storeerror.h"

#include <QDir>
#include <QFile>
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

QStringList statements(const QString &sql)
{
    QStringList out;
    QString current;
    for (const QString &line : sql.split(u'\n')) {
        const QString trimmed = line.trimmed();
        if (trimmed.startsWith(QLatin1String("--")) || trimmed.isEmpty())
            continue;
        current += line + u'\n';
        if (trimmed.endsWith(u';')) {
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
    if (!q.exec(QStringLiteral("SELECT MAX(version) FROM schema_version")) || !q.next())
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
        } catch (const StoreError &) {
            StoreBackend::rollback(db);
            throw;
        }
        if (version == 0)
            steps.prepend(QStringLiteral("CREATE TABLE schema_version (version INTEGER NOT NULL, applied_at TEXT NOT NULL)"));
        QSqlQuery q(db);
        for (const QString &statement : steps) {
            if (!q.exec(statement)) {
                const QString error = q.lastError().text();
                StoreBackend::rollback(db);
                throw StoreError(StoreError::Schema, label, QString(), name,
                                 QStringLiteral("migration to version %1 failed and was rolled back: %2").arg(version + 1).arg(error));
            }
        }
        // The time is bound, not SQL: datetime('now') and now() are each one engine's.
        try {
            sql::run(db, QStringLiteral("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)"), {version + 1, sql::now()},
                     label, QString());
            StoreBackend::commit(db, label);
        } catch (const StoreError &e) {
            StoreBackend::rollback(db);
            throw StoreError(StoreError::Schema, label, QString(), name, e.text());
        }
    }
}

} // namespace failurespot
