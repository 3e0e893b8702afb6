#pragma once

#include "store/labelstore.h"
#include "store/schemamigrator.h"
#include "store/storebackend.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>

#include <memory>
#include <optional>

// For the upgrade tests: a database at an older schema `version` holding dataset "fp" with the
// failed trajectory demo_0 (T = 20) and annotator "old"'s labeled failure at t_dev 7, written
// with that version's own tables; `mode` fills failure_mode (which exists from version 2).
// Returns the error text, empty on success.
inline QString createOldSchemaDatabase(const QString &location, int version, const QString &mode = {})
{
    const QString connection = QStringLiteral("old-schema-%1").arg(version);
    QString error;
    {
        QSqlDatabase db = failurespot::StoreBackend::forLocation(location).open(connection, 1000);
        failurespot::SchemaMigrator::migrate(db, location, version);
        const QString modeColumn = mode.isEmpty() ? QString() : QStringLiteral(", failure_mode");
        const QString modeValue = mode.isEmpty() ? QString() : QStringLiteral(", '%1'").arg(mode);
        QSqlQuery q(db);
        for (const QString &statement :
             {QStringLiteral("INSERT INTO datasets (fingerprint, path, registered_at) VALUES ('fp', '/x.h5', 'now')"),
              QStringLiteral("INSERT INTO trajectories (dataset_id, trajectory_key, length, success) VALUES (1, 'demo_0', 20, 0)"),
              QStringLiteral("INSERT INTO annotations (trajectory_id, annotator, outcome, t_dev, status, source, created_at, updated_at%1) "
                             "VALUES (1, 'old', 'failure', 7, 'labeled', 'human', '2026-01-01T00:00:00.000Z', '2026-01-01T00:00:00.000Z'%2)")
                  .arg(modeColumn, modeValue)})
            if (error.isEmpty() && !q.exec(statement))
                error = q.lastError().text();
        if (error.isEmpty() && failurespot::SchemaMigrator::currentVersion(db) != version)
            error = QStringLiteral("the database is not at version %1").arg(version);
        db.close();
    }
    QSqlDatabase::removeDatabase(connection);
    return error;
}

// What an upgrade test opens: the database createOldSchemaDatabase wrote at `version`, opened by
// a LabelStore (which upgrades it), and annotator "old"'s label read back from it.
struct UpgradedDatabase
{
    std::unique_ptr<failurespot::LabelStore> store;
    std::optional<failurespot::Annotation> old;
    QString error; // empty when the database was written, is at the latest version and has the label
};

inline UpgradedDatabase upgradeOldSchemaDatabase(const QString &location, int version, const QString &mode = {})
{
    UpgradedDatabase u;
    u.error = createOldSchemaDatabase(location, version, mode);
    if (!u.error.isEmpty())
        return u;
    u.store = std::make_unique<failurespot::LabelStore>(location);
    const int latest = failurespot::SchemaMigrator::latestVersion();
    u.old = u.store->find(QStringLiteral("fp"), QStringLiteral("demo_0"), QStringLiteral("old"));
    if (u.store->schemaVersion() != latest)
        u.error = QStringLiteral("version %1 opened as version %2, not the latest %3").arg(version).arg(u.store->schemaVersion()).arg(latest);
    else if (!u.old)
        u.error = QStringLiteral("annotator old's label on demo_0 is gone after the upgrade from version %1").arg(version);
    return u;
}
