#pragma once

#include "storeerror.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QString>

namespace failurespot {

// Where a label database lives and everything its SQL engine does differently: the driver and
// connection settings (SQLite PRAGMAs, PostgreSQL session settings), the write lock (SQLite's
// BEGIN IMMEDIATE, a transaction-scoped advisory lock on PostgreSQL), the schema placeholders,
// id sequences and the mapping of driver errors to StoreError. The label store, the migrator
// and the store copy use only this, so no dialect test is spread through them.
//
// Locations: "postgresql://[user@]host[:port]/dbname[?key=value...]" (also "postgres://", and
// "postgresql:///dbname?host=/socket/dir" for a Unix socket) is a PostgreSQL database; anything
// else is the path of a SQLite file. A password in the URL is refused: libpq takes it from
// PGPASSWORD or ~/.pgpass, so it never appears on a command line or in an error message.
class StoreBackend
{
public:
    enum Kind { Sqlite, Postgres };

    // Throws StoreError(Io) for a malformed PostgreSQL URL or one carrying a password.
    static StoreBackend forLocation(const QString &location);
    // The backend of an open connection (the schema migrator is handed only the handle).
    static StoreBackend forConnection(const QSqlDatabase &db);
    static bool isServerLocation(const QString &location);

    Kind kind() const { return m_kind; }
    // The location as given; errors name it (it never holds a password).
    const QString &location() const { return m_location; }
    QString driverName() const;
    // For PostgreSQL: the parts of the URL as libpq receives them.
    const QString &host() const { return m_host; }
    int port() const { return m_port; }
    const QString &user() const { return m_user; }
    const QString &databaseName() const { return m_database; }
    const QString &options() const { return m_options; }

    // What can be checked before connecting: the SQLite file's folder exists.
    void checkLocation() const;
    // Adds connection `name` and opens it with the store's settings (durability, foreign keys,
    // how long a writer waits for the lock); throws StoreError(Io). Settings travel with the
    // connection, so a PostgreSQL connection reopened after a server restart keeps them.
    QSqlDatabase open(const QString &name, int busyTimeoutMs) const;

    // A write transaction holding the database's one writer lock, so concurrent writers queue
    // exactly as on SQLite. While it is open, a lost connection is not silently reopened.
    void beginWrite(QSqlDatabase &db, const QString &database, const QString &trajectory = {}) const;
    // A read-only transaction that sees one consistent state while others keep writing.
    void beginSnapshot(QSqlDatabase &db, const QString &database) const;
    static void commit(QSqlDatabase &db, const QString &database, const QString &trajectory = {});
    static void rollback(QSqlDatabase &db);
    static bool inTransaction(const QSqlDatabase &db);

    // Schema SQL with its {{PLACEHOLDERS}} replaced for this engine; throws StoreError(Schema)
    // naming `file` when one is unknown.
    QString dialect(const QString &sql, const QString &file) const;
    // After rows were copied with their ids: the next generated id follows the largest.
    void syncIdSequence(QSqlDatabase &db, const QString &table) const;

    // The time leases are measured by, ISO 8601 UTC: the server's clock on PostgreSQL (clients
    // on different machines disagree by seconds), this machine's for a SQLite file.
    QString currentTime(QSqlDatabase &db, const QString &database) const;
    // PostgreSQL: inside a write transaction, tells every listener (LabelChangeNotifier) that
    // dataset `fingerprint` changed; delivered at COMMIT, dropped on ROLLBACK. SQLite: nothing.
    static void notifyChanged(QSqlDatabase &db, const QString &fingerprint, const QString &database);
    static QString notificationChannel() { return QStringLiteral("failurespot_labels"); }

    // Maps a driver error of `db` to the store's error kinds.
    static StoreError errorFor(const QSqlDatabase &db, const QSqlError &error, const QString &database,
                               const QString &trajectory);
    // True when the server went away (restart, network): the connection must be reopened.
    static bool connectionLost(const QSqlDatabase &db, const QSqlError &error);

private:
    StoreBackend(Kind kind, const QString &location);

    Kind m_kind;
    QString m_location;
    QString m_host, m_user, m_database, m_options, m_serverOptions;
    int m_port = -1;
};

} // namespace failurespot
