#include "moderesolver.h"

#include "labelcsv.h"
#include "storeerror.h"

#include <QFile>

namespace failurespot {

std::map<QString, QString> readModeMap(const QString &file, const FailureTaxonomy &taxonomy)
{
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly))
        throw StoreError(StoreError::Io, file, QString(), QString(), QStringLiteral("cannot read: %1").arg(in.errorString()));
    const std::vector<QStringList> records = parseCsv(in.readAll(), file);
    const QStringList header = records.empty() ? QStringList() : records.front();
    const qsizetype nameColumn = header.indexOf(QStringLiteral("name")), modeColumn = header.indexOf(QStringLiteral("mode"));
    if (nameColumn < 0 || modeColumn < 0)
        throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("header"),
                         QStringLiteral("a mode map needs the columns 'name' and 'mode'"));
    std::map<QString, QString> map;
    for (size_t r = 1; r < records.size(); ++r) {
        const QString name = records[r].value(nameColumn).trimmed(), mode = records[r].value(modeColumn).trimmed();
        if (name.isEmpty() && mode.isEmpty())
            continue; // a blank line
        const ModeDefinition *target = taxonomy.match(mode);
        if (!target)
            throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("mode"),
                             QStringLiteral("row %1: '%2' is not one of: %3").arg(r).arg(mode, taxonomy.ids().join(QStringLiteral(", "))));
        const QString key = FailureTaxonomy::matchKey(name);
        if (key.isEmpty())
            throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("name"), QStringLiteral("row %1: empty name").arg(r));
        if (const auto earlier = map.find(key); earlier != map.end() && earlier->second != target->id)
            throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("name"),
                             QStringLiteral("row %1: '%2' is mapped twice, onto '%3' and '%4'").arg(r).arg(name, earlier->second, target->id));
        map[key] = target->id;
    }
    return map;
}

ModeResolver::ModeResolver(FailureTaxonomy taxonomy, std::map<QString, QString> modeMap, bool strict)
    : m_taxonomy(std::move(taxonomy))
    , m_map(std::move(modeMap))
    , m_strict(strict)
{
}

QString ModeResolver::resolve(const QString &text, const QString &name)
{
    const QString given = text.trimmed(), named = name.trimmed();
    if (given.isEmpty())
        return QString();
    for (const QString &candidate : {given, named}) {
        if (candidate.isEmpty())
            continue;
        if (const auto mapped = m_map.find(FailureTaxonomy::matchKey(candidate)); mapped != m_map.end())
            return mapped->second;
    }
    for (const QString &candidate : {given, named})
        if (const ModeDefinition *known = candidate.isEmpty() ? nullptr : m_taxonomy.match(candidate))
            return known->id;
    const QString id = uniqueId(given);
    if (m_strict || id.isEmpty())
        return text;
    ModeDefinition mode{id, named.isEmpty() ? given : named, QString(), m_taxonomy.nextOrder(), false};
    m_taxonomy.append(mode);
    m_new.push_back(mode);
    return id;
}

QString ModeResolver::uniqueId(const QString &name) const
{
    // "missed.dropped" and an existing "missed-dropped" differ as names but share an id.
    const QString base = FailureTaxonomy::idForName(name);
    QString id = base;
    for (int n = 2; !id.isEmpty() && m_taxonomy.match(id); ++n)
        id = QStringLiteral("%1-%2").arg(base).arg(n);
    return id;
}

} // namespace failurespot
