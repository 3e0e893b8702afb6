#include "storemigration.h"

#include "labelstore.h"
#include "sqlitesupport.h"
#include "storebackend.h"

#include <QSqlQuery>
#include <QSqlRecord>

#include <iterator>
#include <string_view>

namespace failurespot {

using namespace sql;

namespace {

struct Table
{
    const char *name;
    const char *order;
};

// In an order every reference points backwards: a row's dataset, trajectory, parent model,
// reverted event or round is copied before it.
constexpr Table kTables[] = {
    {"datasets", "id"},         {"trajectories", "id"}, {"annotations", "id"},         {"events", "id"},
    {"model_versions", "id"},   {"rounds", "id"},       {"round_entries", "round_id, rank"},
    {"failure_modes", "id"},    {"mode_events", "id"},
};

// Every new database holds the seed taxonomy; only edits (which leave mode events) make a
// target worth protecting.
bool seededOnly(const Table &t)
{
    return std::string_view(t.name) == "failure_modes";
}

QString tableName(const Table &t)
{
    return QString::fromLatin1(t.name);
}

qint64 count(QSqlDatabase &db, const QString &table, const QString &database)
{
    QSqlQuery q = run(db, QStringLiteral("SELECT COUNT(*) FROM %1").arg(table), {}, database);
    return q.next() ? q.value(0).toLongLong() : 0;
}

} // namespace

qint64 copyLabelStore(LabelStore &from, LabelStore &to, bool force, const ProgressCallback &progress)
{
    if (from.path() == to.path())
        throw StoreError(StoreError::Conflict, to.path(), QString(), QString(), QStringLiteral("the source and the target are the same database"));
    if (from.schemaVersion() != to.schemaVersion())
        throw StoreError(StoreError::Schema, to.path(), QString(), QStringLiteral("schema_version"),
                         QStringLiteral("schema version %1 differs from the source's %2 (%3)")
                             .arg(to.schemaVersion()).arg(from.schemaVersion()).arg(from.path()));
    QSqlDatabase source = from.connection();
    QSqlDatabase target = to.connection();
    qint64 copied = 0;
    from.backend().beginSnapshot(source, from.path());
    try {
        qint64 total = 0;
        for (const Table &t : kTables)
            total += count(source, tableName(t), from.path());
        to.backend().beginWrite(target, to.path());
        try {
            bool empty = true;
            for (const Table &t : kTables)
                empty = empty && (seededOnly(t) || count(target, tableName(t), to.path()) == 0);
            if (!empty && !force)
                throw StoreError(StoreError::Conflict, to.path(), QString(), QString(),
                                 QStringLiteral("the target database is not empty; use --force to replace its contents"));
            // Dependents first, so no reference is left dangling for a moment.
            for (auto t = std::rbegin(kTables); t != std::rend(kTables); ++t)
                run(target, QStringLiteral("DELETE FROM %1").arg(tableName(*t)), {}, to.path());
            for (const Table &t : kTables) {
                const QString table = tableName(t);
                QSqlQuery rows(source);
                rows.setForwardOnly(true);
                if (!rows.exec(QStringLiteral("SELECT * FROM %1 ORDER BY %2").arg(table, QLatin1String(t.order))))
                    throw failure(source, rows, from.path(), QString());
                const QSqlRecord record = rows.record();
                QStringList columns, marks;
                for (int c = 0; c < record.count(); ++c) {
                    columns << record.fieldName(c);
                    marks << QStringLiteral("?");
                }
                QSqlQuery insert(target);
                if (!insert.prepare(QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)").arg(table, columns.join(QStringLiteral(", ")),
                                                                                           marks.join(QStringLiteral(", ")))))
                    throw failure(target, insert, to.path(), QString());
                while (rows.next()) {
                    for (int c = 0; c < record.count(); ++c)
                        insert.addBindValue(rows.value(c));
                    if (!insert.exec())
                        throw failure(target, insert, to.path(), QString());
                    if (++copied % 200 == 0 && !reportProgress(progress, copied, total, table))
                        throw Cancelled{};
                }
                if (t.order == std::string_view("id"))
                    to.backend().syncIdSequence(target, table);
            }
            if (!reportProgress(progress, copied, total, QStringLiteral("commit")))
                throw Cancelled{};
            StoreBackend::commit(target, to.path());
        } catch (...) {
            StoreBackend::rollback(target);
            throw;
        }
    } catch (...) {
        StoreBackend::rollback(source);
        throw;
    }
    StoreBackend::rollback(source); // the snapshot only read
    return copied;
}

} // namespace failurespot
