#pragma once

#include "storeerror.h"

#include <QSqlQuery>
#include <QVariant>

#include <initializer_list>

namespace failurespot::sql {

// SQLite's primary result code of the last error of `query` (extended codes folded).
int resultCode(const QSqlError &error);

// Maps an SQL error to the store's error kinds: busy/locked, read-only, full disk and other I/O
// problems, constraint violations; everything else is Io with SQLite's message.
StoreError toStoreError(const QSqlError &error, const QString &database, const QString &trajectory);

// Prepares and runs a statement with positional bound values; throws StoreError.
QSqlQuery run(QSqlDatabase &db, const QString &sql, std::initializer_list<QVariant> values,
              const QString &database, const QString &trajectory = {});

// ISO 8601 UTC with milliseconds, the store's one time format.
QString now();
QDateTime parseTime(const QVariant &v);

// -1 / empty string <-> NULL.
QVariant nullableInt(int v);
QVariant nullableText(const QString &s);

} // namespace failurespot::sql
