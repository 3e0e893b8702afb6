#pragma once

#include "storeerror.h"

#include <QSqlQuery>
#include <QVariant>

#include <initializer_list>
#include <type_traits>
#include <vector>

namespace failurespot::sql {

// SQL helpers shared by both backends, and SQLite's error codes.

// SQLite's primary result code of the last error of `query` (extended codes folded).
int resultCode(const QSqlError &error);

// Maps an SQLite error to the store's error kinds: busy/locked, read-only, full disk and other I/O
// problems, constraint violations; everything else is Io with SQLite's message.
StoreError toStoreError(const QSqlError &error, const QString &database, const QString &trajectory);

// Prepares and runs a statement with positional bound values; throws StoreError (mapped by
// the connection's backend, see storebackend.h). Outside a write transaction, a statement that
// finds the server gone reopens the connection and runs once more, so a PostgreSQL restart
// costs no user-visible error; inside one the transaction is lost and the error is thrown.
QSqlQuery run(QSqlDatabase &db, const QString &sql, std::initializer_list<QVariant> values,
              const QString &database, const QString &trajectory = {});
// run() for an INSERT: appends RETURNING id (SQLite >= 3.35 and PostgreSQL both have it;
// QPSQL has no usable lastInsertId) and returns the new row's id.
qint64 insertId(QSqlDatabase &db, const QString &sql, std::initializer_list<QVariant> values,
                const QString &database, const QString &trajectory = {});
// The StoreError for the last error of `q` on `db`.
StoreError failure(const QSqlDatabase &db, const QSqlQuery &q, const QString &database, const QString &trajectory);

// ISO 8601 UTC with milliseconds, the store's one time format.
QString now();
QDateTime parseTime(const QVariant &v);

// -1 / 0 / empty string <-> NULL.
QVariant nullableInt(int v);
QVariant nullableId(qint64 id);
QVariant nullableText(const QString &s);

// The remaining rows of a query run by run(), each made into a value by `fromRow`.
template <typename FromRow>
auto rowsOf(QSqlQuery q, FromRow fromRow)
{
    std::vector<std::decay_t<std::invoke_result_t<FromRow &, const QSqlQuery &>>> out;
    while (q.next())
        out.push_back(fromRow(static_cast<const QSqlQuery &>(q)));
    return out;
}

} // namespace failurespot::sql
