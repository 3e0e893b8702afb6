#include "storebackend.h"

#include "sqlitesupport.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSqlDriver>
#include <QSqlQuery>
#include <QUrl>
#include <QUrlQuery>

namespace failurespot {

namespace {

// The one writer lock of a PostgreSQL label database (any constant works; this one spells
// "FSLB" so it is recognisable in pg_locks).
constexpr qint64 kWriterLockKey = 0x46534c42;
constexpr const char *kInTransaction = "failurespotInTransaction";

QString conninfoQuote(const QString &value)
{
    QString v = value;
    v.replace(u'\\', QStringLiteral("\\\\")).replace(u'\'', QStringLiteral("\\'"));
    return u'\'' + v + u'\'';
}

StoreError badUrl(const QString &shown, const QString &why)
{
    return StoreError(StoreError::Io, shown, QString(), QStringLiteral("location"), why);
}

StoreError postgresError(const QSqlError &error, const QString &database, const QString &trajectory)
{
    const QString code = error.nativeErrorCode();
    QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText().trimmed();
    if (code == QLatin1String("42501") || code == QLatin1String("42704") || code == QLatin1String("22023")) {
        // The roles' refusals speak for themselves in their first line; the server's CONTEXT
        // (which PL/pgSQL function raised it) would only bury it.
        text = text.section(u'\n', 0, 0).remove(QRegularExpression(QStringLiteral("^ERROR:\\s*")));
    }
    if (code == QLatin1String("55P03") || code == QLatin1String("40001") || code == QLatin1String("40P01"))
        return StoreError(StoreError::Busy, database, trajectory, QString(),
                          QStringLiteral("the database stayed busy (another writer held it too long): %1").arg(text));
    if (code == QLatin1String("25006"))
        return StoreError(StoreError::ReadOnly, database, trajectory, QString(),
                          QStringLiteral("the database is read-only; your label is kept in memory, save it elsewhere: %1").arg(text));
    if (code == QLatin1String("53100"))
        return StoreError(StoreError::Io, database, trajectory, QString(),
                          QStringLiteral("the server's disk is full; your label is kept in memory, save it elsewhere: %1").arg(text));
    // The roles' refusals: a missing privilege, or a trigger's check (which names what it refused).
    if (code == QLatin1String("42501"))
        return StoreError(StoreError::Permission, database, trajectory, QString(),
                          QStringLiteral("refused by the server (your role may not do this): %1 (42501). Nothing was written, and this is "
                                         "not retried: ask the database's admin (failurespot-cli labels roles DB --list)")
                              .arg(text));
    if (code == QLatin1String("42704"))
        return StoreError(StoreError::NotFound, database, trajectory, QString(), text);
    if (code == QLatin1String("22023"))
        return StoreError(StoreError::Validation, database, trajectory, QString(), text);
    if (code.startsWith(QLatin1String("23")))
        return StoreError(StoreError::Conflict, database, trajectory, QString(), text);
    if (code == QLatin1String("42P01") || code == QLatin1String("42703"))
        return StoreError(StoreError::Schema, database, trajectory, QString(),
                          QStringLiteral("not a FailureSpot label database, or damaged: %1").arg(text));
    if (code.startsWith(QLatin1String("08")) || code.startsWith(QLatin1String("57P")) || code.isEmpty())
        return StoreError(StoreError::Io, database, trajectory, QString(),
                          QStringLiteral("lost the connection to the database server; your label is kept in memory: %1").arg(text));
    return StoreError(StoreError::Io, database, trajectory, QString(), text);
}

} // namespace

StoreBackend::StoreBackend(Kind kind, const QString &location)
    : m_kind(kind)
    , m_location(location)
{
}

bool StoreBackend::isServerLocation(const QString &location)
{
    return location.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive)
        || location.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

StoreBackend StoreBackend::forLocation(const QString &location)
{
    if (!isServerLocation(location))
        return StoreBackend(Sqlite, location);
    const QUrl url(location, QUrl::StrictMode);
    if (!url.password().isEmpty()) {
        QUrl shown = url;
        shown.setPassword(QStringLiteral("***"));
        throw badUrl(shown.toString(),
                     QStringLiteral("a password in the URL is not accepted (it would be visible on the command line); "
                                    "set PGPASSWORD or put it in ~/.pgpass"));
    }
    if (!url.isValid())
        throw badUrl(location, QStringLiteral("not a valid PostgreSQL URL (%1); expected postgresql://user@host:port/dbname")
                                   .arg(url.errorString()));
    StoreBackend b(Postgres, location);
    b.m_host = url.host(QUrl::FullyDecoded);
    b.m_port = url.port(-1);
    b.m_user = url.userName(QUrl::FullyDecoded);
    b.m_database = url.path(QUrl::FullyDecoded).mid(1);
    QStringList options;
    const QUrlQuery query(url);
    for (const auto &[key, value] : query.queryItems(QUrl::FullyDecoded)) {
        if (key == QLatin1String("host"))
            b.m_host = value;
        else if (key == QLatin1String("port"))
            b.m_port = value.toInt();
        else if (key == QLatin1String("user"))
            b.m_user = value;
        else if (key == QLatin1String("dbname"))
            b.m_database = value;
        else if (key == QLatin1String("password")) {
            QUrl shown = url;
            QUrlQuery masked(query);
            masked.removeAllQueryItems(key);
            masked.addQueryItem(key, QStringLiteral("***"));
            shown.setQuery(masked);
            throw badUrl(shown.toString(), QStringLiteral("a password in the URL is not accepted; set PGPASSWORD or put it in ~/.pgpass"));
        }
        else if (key == QLatin1String("options"))
            b.m_serverOptions = value + u' ';
        else if (!key.contains(QRegularExpression(QStringLiteral("^[a-z_]+$"))))
            throw badUrl(location, QStringLiteral("'%1' is not a connection parameter").arg(key));
        else
            options << key + u'=' + conninfoQuote(value);
    }
    if (b.m_database.isEmpty() || b.m_database.contains(u'/'))
        throw badUrl(location, QStringLiteral("the URL names no database; expected postgresql://user@host:port/dbname"));
    if (!options.join(u' ').contains(QLatin1String("connect_timeout=")))
        options << QStringLiteral("connect_timeout='10'");
    options << QStringLiteral("application_name='failurespot'");
    b.m_options = options.join(u';');
    return b;
}

StoreBackend StoreBackend::forConnection(const QSqlDatabase &db)
{
    return StoreBackend(db.driverName() == QLatin1String("QPSQL") ? Postgres : Sqlite, db.databaseName());
}

QString StoreBackend::driverName() const
{
    return m_kind == Postgres ? QStringLiteral("QPSQL") : QStringLiteral("QSQLITE");
}

void StoreBackend::checkLocation() const
{
    if (m_kind != Sqlite)
        return;
    const QFileInfo file(m_location);
    if (!file.absoluteDir().exists())
        throw StoreError(StoreError::Io, m_location, QString(), QString(),
                         QStringLiteral("the folder %1 does not exist").arg(file.absolutePath()));
}

QSqlDatabase StoreBackend::open(const QString &name, int busyTimeoutMs) const
{
    QString failure;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(driverName(), name);
        if (!db.isValid()) {
            failure = QStringLiteral("the Qt SQL driver %1 is not available%2")
                          .arg(driverName(), m_kind == Postgres ? QStringLiteral(" (install libqt6sql6-psql)") : QString());
        } else if (m_kind == Sqlite) {
            db.setDatabaseName(m_location);
            db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(busyTimeoutMs));
            if (!db.open())
                failure = QStringLiteral("cannot open the label database: %1").arg(db.lastError().text());
        } else {
            db.setHostName(m_host);
            db.setPort(m_port);
            db.setUserName(m_user);
            db.setDatabaseName(m_database);
            // lock_timeout bounds the wait for the writer lock like SQLite's busy timeout (0
            // would mean forever); synchronous_commit=on makes COMMIT wait for the disk.
            const QString session = QStringLiteral("%1-c lock_timeout=%2 -c synchronous_commit=on -c client_min_messages=warning")
                                        .arg(m_serverOptions, QString::number(std::max(1, busyTimeoutMs)));
            db.setConnectOptions(m_options + QStringLiteral(";options=") + conninfoQuote(session));
            if (!db.open())
                failure = QStringLiteral("cannot connect to the label database: %1").arg(db.lastError().text().trimmed());
        }
        if (failure.isEmpty() && m_kind == Sqlite) {
            QSqlQuery q(db);
            // WAL lets readers run while one writer commits; FULL makes every commit durable.
            if (q.exec(QStringLiteral("PRAGMA journal_mode=WAL")) && q.next() && q.value(0).toString() != QLatin1String("wal")
                && QFileInfo(m_location).isWritable())
                failure = QStringLiteral("cannot switch the database to WAL");
            q.exec(QStringLiteral("PRAGMA synchronous=FULL"));
            q.exec(QStringLiteral("PRAGMA foreign_keys=ON"));
        }
        if (failure.isEmpty())
            return db;
    }
    // No half-configured connection stays registered for a later call to pick up.
    QSqlDatabase::removeDatabase(name);
    throw StoreError(StoreError::Io, m_location, QString(), QString(), failure);
}

void StoreBackend::beginWrite(QSqlDatabase &db, const QString &database, const QString &trajectory) const
{
    if (m_kind == Sqlite) {
        // IMMEDIATE takes the write lock up front, so two writers never deadlock upgrading
        // from a read lock; the busy timeout then queues them.
        sql::run(db, QStringLiteral("BEGIN IMMEDIATE"), {}, database, trajectory);
        db.driver()->setProperty(kInTransaction, true);
        return;
    }
    sql::run(db, QStringLiteral("BEGIN"), {}, database, trajectory);
    db.driver()->setProperty(kInTransaction, true);
    // One writer at a time, released by COMMIT/ROLLBACK: undo/redo and save read the state
    // they change, and this keeps them as serial as on SQLite without serialization retries.
    try {
        sql::run(db, QStringLiteral("SELECT pg_advisory_xact_lock(%1)").arg(kWriterLockKey), {}, database, trajectory);
    } catch (const StoreError &) {
        rollback(db); // a lock timeout aborts the transaction; the caller retries from scratch
        throw;
    }
}

void StoreBackend::beginSnapshot(QSqlDatabase &db, const QString &database) const
{
    // SQLite's deferred BEGIN pins the snapshot at the first read (WAL keeps it for us).
    sql::run(db, m_kind == Postgres ? QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY") : QStringLiteral("BEGIN"), {},
             database);
    db.driver()->setProperty(kInTransaction, true);
}

void StoreBackend::commit(QSqlDatabase &db, const QString &database, const QString &trajectory)
{
    sql::run(db, QStringLiteral("COMMIT"), {}, database, trajectory);
    db.driver()->setProperty(kInTransaction, false);
}

void StoreBackend::rollback(QSqlDatabase &db)
{
    QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
    db.driver()->setProperty(kInTransaction, false);
}

bool StoreBackend::inTransaction(const QSqlDatabase &db)
{
    return db.driver() && db.driver()->property(kInTransaction).toBool();
}

QString StoreBackend::dialect(const QString &sql, const QString &file) const
{
    const bool pg = m_kind == Postgres;
    QString out = sql;
    out.replace(QLatin1String("{{AUTOINCREMENT_PK}}"),
                pg ? QLatin1String("BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY") : QLatin1String("INTEGER PRIMARY KEY"));
    // PostgreSQL's REAL is 4 bytes; seconds spent and U_i must round-trip as doubles.
    out.replace(QLatin1String("{{REAL}}"), pg ? QLatin1String("DOUBLE PRECISION") : QLatin1String("REAL"));
    const QRegularExpressionMatch left = QRegularExpression(QStringLiteral("\\{\\{[A-Z_]*\\}\\}")).match(out);
    if (left.hasMatch())
        throw StoreError(StoreError::Schema, m_location, QString(), file,
                         QStringLiteral("unknown schema placeholder %1").arg(left.captured()));
    return out;
}

void StoreBackend::syncIdSequence(QSqlDatabase &db, const QString &table) const
{
    if (m_kind != Postgres)
        return; // SQLite's next rowid is always max(id) + 1
    sql::run(db,
             QStringLiteral("SELECT setval(pg_get_serial_sequence('%1', 'id'), COALESCE((SELECT MAX(id) FROM %1), 0) + 1, false)").arg(table),
             {}, m_location);
}

QString StoreBackend::currentTime(QSqlDatabase &db, const QString &database) const
{
    if (m_kind != Postgres)
        return sql::now();
    QSqlQuery q = sql::run(db, QStringLiteral("SELECT to_char(clock_timestamp() AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')"),
                           {}, database);
    return q.next() ? q.value(0).toString() : sql::now();
}

void StoreBackend::notifyChanged(QSqlDatabase &db, const QString &fingerprint, const QString &database)
{
    if (db.driverName() != QLatin1String("QPSQL"))
        return;
    // pg_notify rather than NOTIFY: NOTIFY cannot take a bound payload.
    sql::run(db, QStringLiteral("SELECT pg_notify(?, ?)"), {notificationChannel(), fingerprint}, database);
}

StoreError StoreBackend::errorFor(const QSqlDatabase &db, const QSqlError &error, const QString &database, const QString &trajectory)
{
    if (db.driverName() == QLatin1String("QPSQL"))
        return postgresError(error, database, trajectory);
    return sql::toStoreError(error, database, trajectory);
}

bool StoreBackend::connectionLost(const QSqlDatabase &db, const QSqlError &error)
{
    if (db.driverName() != QLatin1String("QPSQL"))
        return false;
    const QString code = error.nativeErrorCode();
    if (code.startsWith(QLatin1String("08")) || code == QLatin1String("57P01") || code == QLatin1String("57P02")
        || code == QLatin1String("57P03"))
        return true;
    const QString text = error.text();
    return code.isEmpty()
        && (error.type() == QSqlError::ConnectionError || text.contains(QLatin1String("server closed the connection"))
            || text.contains(QLatin1String("no connection to the server")) || text.contains(QLatin1String("terminating connection")));
}

} // namespace failurespot
