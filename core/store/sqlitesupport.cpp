#include "sqlitesupport.h"

#include "storebackend.h"

#include <QDateTime>
#include <QSqlError>
#include <QTimeZone>

namespace failurespot::sql {

int resultCode(const QSqlError &error)
{
    bool ok = false;
    const int code = error.nativeErrorCode().toInt(&ok);
    return ok ? (code & 0xff) : -1;
}

StoreError toStoreError(const QSqlError &error, const QString &database, const QString &trajectory)
{
    const QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText();
    switch (resultCode(error)) {
    case 5:  // SQLITE_BUSY
    case 6:  // SQLITE_LOCKED
        return StoreError(StoreError::Busy, database, trajectory, QString(),
                          QStringLiteral("the database stayed busy (another writer held it too long): %1").arg(text));
    case 8:  // SQLITE_READONLY
        return StoreError(StoreError::ReadOnly, database, trajectory, QString(),
                          QStringLiteral("the database is read-only; your label is kept in memory, save it elsewhere: %1").arg(text));
    case 13: // SQLITE_FULL
        return StoreError(StoreError::Io, database, trajectory, QString(),
                          QStringLiteral("the disk is full; your label is kept in memory, save it elsewhere: %1").arg(text));
    case 10: // SQLITE_IOERR
    case 14: // SQLITE_CANTOPEN
        return StoreError(StoreError::Io, database, trajectory, QString(),
                          QStringLiteral("cannot write the database file; your label is kept in memory: %1").arg(text));
    case 19: // SQLITE_CONSTRAINT
        return StoreError(StoreError::Conflict, database, trajectory, QString(), text);
    case 11: // SQLITE_CORRUPT
    case 26: // SQLITE_NOTADB
        return StoreError(StoreError::Schema, database, trajectory, QString(),
                          QStringLiteral("not a FailureSpot label database, or damaged: %1").arg(text));
    default:
        return StoreError(StoreError::Io, database, trajectory, QString(), text);
    }
}

QSqlQuery run(QSqlDatabase &db, const QString &sql, std::initializer_list<QVariant> values,
              const QString &database, const QString &trajectory)
{
    for (int attempt = 0;; ++attempt) {
        QSqlQuery q(db);
        // Without values the statement runs unprepared: QPSQL prepares on the server, which
        // cannot PREPARE BEGIN or COMMIT.
        if (values.size() == 0 ? q.exec(sql) : q.prepare(sql)) {
            for (const QVariant &v : values)
                q.addBindValue(v);
            if (values.size() == 0 || q.exec())
                return q;
        }
        const QSqlError error = q.lastError();
        if (attempt == 0 && StoreBackend::connectionLost(db, error) && !StoreBackend::inTransaction(db)) {
            q = QSqlQuery();
            db.close();
            if (db.open())
                continue;
        }
        throw StoreBackend::errorFor(db, error, database, trajectory);
    }
}

qint64 insertId(QSqlDatabase &db, const QString &sql, std::initializer_list<QVariant> values,
                const QString &database, const QString &trajectory)
{
    QSqlQuery q = run(db, sql + QStringLiteral(" RETURNING id"), values, database, trajectory);
    const qint64 id = q.next() ? q.value(0).toLongLong() : 0;
    // An unfinished statement would keep SQLite from committing.
    q.finish();
    return id;
}

StoreError failure(const QSqlDatabase &db, const QSqlQuery &q, const QString &database, const QString &trajectory)
{
    return StoreBackend::errorFor(db, q.lastError(), database, trajectory);
}

QString now()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

QDateTime parseTime(const QVariant &v)
{
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    t.setTimeSpec(Qt::UTC);
    return t;
}

QVariant nullableInt(int v)
{
    return v < 0 ? QVariant(QMetaType(QMetaType::Int)) : QVariant(v);
}

QVariant nullableId(qint64 id)
{
    return id == 0 ? QVariant(QMetaType(QMetaType::LongLong)) : QVariant(id);
}

QVariant nullableText(const QString &s)
{
    return s.isEmpty() ? QVariant(QMetaType(QMetaType::QString)) : QVariant(s);
}

} // namespace failurespot::sql
