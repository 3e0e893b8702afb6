#pragma once

#include <QSqlDatabase>
#include <QString>

namespace failurespot {

// Brings a database to a schema version by applying the numbered SQL files in
// resources/schema (compiled in), each step in its own transaction, rolled back on error. The
// version lives in the schema_version table. The SQL is kept in one place for SQLite and
// PostgreSQL: the files use the common subset plus {{PLACEHOLDERS}} that StoreBackend::dialect
// replaces per engine. Each step runs under the database's writer lock.
class SchemaMigrator
{
public:
    static int latestVersion();
    static int currentVersion(QSqlDatabase &db);
    // Throws StoreError(Schema) naming `label` (the database path) and the failing step.
    static void migrate(QSqlDatabase &db, const QString &label, int target = latestVersion());
};

} // namespace failurespot
