#include "sqlitesupport.h"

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
    QSqlQuery q(db);
    if (!q.prepare(sql))
        throw toStoreError(q.lastError(), database, trajectory);
    for (const QVariant &v : values)
        q.addBindValue(v);
    if (!q.exec())
        throw toStoreError(q.lastError(), database, trajectory);
    return q;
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

QVariant nullableText(const QString &s)
{
    return s.isEmpty() ? QVariant(QMetaType(QMetaType::QString)) : QVariant(s);
}

} // namespace failurespot::sql
