#include "taxonomystore.h"

#include "labelstorerows.h"
#include "sqlitesupport.h"
#include "storebackend.h"

#include <QJsonDocument>

namespace failurespot {

using namespace sql;
using namespace storerows;

namespace {

QJsonObject modeToJson(const ModeDefinition &m)
{
    return {{QStringLiteral("id"), m.id},
            {QStringLiteral("name"), m.name},
            {QStringLiteral("description"), m.description},
            {QStringLiteral("order"), m.order},
            {QStringLiteral("retired"), m.retired}};
}

} // namespace

TaxonomyStore::TaxonomyStore(QSqlDatabase &db, const QString &database)
    : m_db(db)
    , m_database(database)
{
}

FailureTaxonomy TaxonomyStore::read()
{
    QSqlQuery q = run(m_db, QStringLiteral("SELECT mode, name, description, display_order, retired FROM failure_modes ORDER BY display_order, id"),
                      {}, m_database);
    std::vector<ModeDefinition> modes;
    while (q.next())
        modes.push_back({q.value(0).toString(), q.value(1).toString(), q.value(2).toString(), q.value(3).toInt(), q.value(4).toInt() != 0});
    return FailureTaxonomy(std::move(modes));
}

const ModeDefinition &TaxonomyStore::existing(const FailureTaxonomy &taxonomy, const QString &id) const
{
    const ModeDefinition *m = taxonomy.find(id);
    if (!m)
        throw StoreError(StoreError::NotFound, m_database, QString(), QStringLiteral("failure_mode"),
                         QStringLiteral("no failure mode '%1' in this database (one of: %2)").arg(id, taxonomy.ids().join(QStringLiteral(", "))));
    return *m;
}

ModeDefinition TaxonomyStore::add(ModeDefinition mode, const QString &author)
{
    const FailureTaxonomy taxonomy = read();
    mode.name = mode.name.trimmed();
    if (const auto problem = taxonomy.problemAdding(mode))
        throw StoreError(StoreError::Validation, m_database, QString(), QStringLiteral("failure_mode"), *problem);
    if (mode.order <= 0)
        mode.order = taxonomy.nextOrder();
    run(m_db, QStringLiteral("INSERT INTO failure_modes (mode, name, description, display_order, retired) VALUES (?, ?, ?, ?, ?)"),
        {mode.id, mode.name, nonNull(mode.description), mode.order, int(mode.retired)}, m_database);
    record(QStringLiteral("add"), author, nullptr, mode);
    return mode;
}

ModeDefinition TaxonomyStore::rename(const QString &id, const QString &name, const QString &author)
{
    const FailureTaxonomy taxonomy = read();
    const ModeDefinition before = existing(taxonomy, id);
    ModeDefinition after = before;
    after.name = name.trimmed();
    if (after.name.isEmpty())
        throw StoreError(StoreError::Validation, m_database, QString(), QStringLiteral("failure_mode"),
                         QStringLiteral("failure mode '%1' needs a name").arg(id));
    // Another mode with a name that matches would make imports ambiguous.
    if (const ModeDefinition *clash = taxonomy.match(after.name); clash && clash->id != id)
        throw StoreError(StoreError::Validation, m_database, QString(), QStringLiteral("failure_mode"),
                         QStringLiteral("'%1' is already failure mode '%2' (\"%3\")").arg(after.name, clash->id, clash->name));
    run(m_db, QStringLiteral("UPDATE failure_modes SET name = ? WHERE mode = ?"), {after.name, id}, m_database);
    record(QStringLiteral("rename"), author, &before, after);
    return after;
}

ModeDefinition TaxonomyStore::setRetired(const QString &id, bool retired, const QString &author)
{
    const ModeDefinition before = existing(read(), id);
    ModeDefinition after = before;
    after.retired = retired;
    if (before.retired == retired)
        return after; // nothing changed: no event
    run(m_db, QStringLiteral("UPDATE failure_modes SET retired = ? WHERE mode = ?"), {int(retired), id}, m_database);
    record(retired ? QStringLiteral("retire") : QStringLiteral("restore"), author, &before, after);
    return after;
}

void TaxonomyStore::record(const QString &kind, const QString &author, const ModeDefinition *before, const ModeDefinition &after)
{
    run(m_db, QStringLiteral("INSERT INTO mode_events (mode, author, kind, before_json, after_json, at) VALUES (?, ?, ?, ?, ?, ?)"),
        {after.id, nonNull(author), kind, jsonText(before ? modeToJson(*before) : QJsonObject()), jsonText(modeToJson(after)), now()}, m_database);
    StoreBackend::notifyChanged(m_db, notificationPayload(), m_database);
}

std::vector<TaxonomyEvent> TaxonomyStore::events(qint64 afterId)
{
    return rowsOf(run(m_db, QStringLiteral("SELECT id, mode, author, kind, before_json, after_json, at FROM mode_events WHERE id > ? ORDER BY id"),
                      {afterId}, m_database),
                  [](const QSqlQuery &q) {
                      return TaxonomyEvent{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString(),
                                           parseJson(q.value(4)), parseJson(q.value(5)), parseTime(q.value(6))};
                  });
}

qint64 TaxonomyStore::latestEventId()
{
    QSqlQuery q = run(m_db, QStringLiteral("SELECT MAX(id) FROM mode_events"), {}, m_database);
    return q.next() ? q.value(0).toLongLong() : 0;
}

} // namespace failurespot
