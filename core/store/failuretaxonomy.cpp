#include "failuretaxonomy.h"

#include "annotation.h"

#include <algorithm>

namespace failurespot {

FailureTaxonomy::FailureTaxonomy(std::vector<ModeDefinition> modes)
    : m_modes(std::move(modes))
{
    std::stable_sort(m_modes.begin(), m_modes.end(), [](const ModeDefinition &a, const ModeDefinition &b) {
        return a.order != b.order ? a.order < b.order : a.id < b.id;
    });
}

FailureTaxonomy FailureTaxonomy::builtIn()
{
    std::vector<ModeDefinition> modes;
    int order = 0;
    for (const QString &id : failureModeNames())
        modes.push_back({id, failureModeTitle(id), QString(), ++order, false});
    return FailureTaxonomy(std::move(modes));
}

QString FailureTaxonomy::matchKey(const QString &text)
{
    QString key;
    for (const QChar c : text.trimmed().toLower())
        if (!c.isSpace() && c != u'-' && c != u'_')
            key += c;
    return key;
}

QString FailureTaxonomy::idForName(const QString &name)
{
    QString id;
    bool gap = false;
    for (const QChar c : name.trimmed().toLower()) {
        if (c.isLetterOrNumber()) {
            if (gap && !id.isEmpty())
                id += u'-';
            id += c;
            gap = false;
        } else {
            gap = true;
        }
    }
    return id;
}

std::vector<ModeDefinition> FailureTaxonomy::activeModes() const
{
    std::vector<ModeDefinition> out;
    std::copy_if(m_modes.begin(), m_modes.end(), std::back_inserter(out), [](const ModeDefinition &m) { return !m.retired; });
    return out;
}

QStringList FailureTaxonomy::ids() const
{
    QStringList out;
    for (const ModeDefinition &m : m_modes)
        out << m.id;
    return out;
}

QStringList FailureTaxonomy::activeIds() const
{
    QStringList out;
    for (const ModeDefinition &m : m_modes)
        if (!m.retired)
            out << m.id;
    return out;
}

const ModeDefinition *FailureTaxonomy::find(const QString &id) const
{
    const auto found = std::find_if(m_modes.begin(), m_modes.end(), [&](const ModeDefinition &m) { return m.id == id; });
    return found == m_modes.end() ? nullptr : &*found;
}

const ModeDefinition *FailureTaxonomy::match(const QString &text) const
{
    if (const ModeDefinition *exact = find(text))
        return exact;
    const QString key = matchKey(text);
    if (key.isEmpty())
        return nullptr;
    // Ids first: a name that happens to spell another mode's id must not win over that id.
    for (const ModeDefinition &m : m_modes)
        if (matchKey(m.id) == key)
            return &m;
    for (const ModeDefinition &m : m_modes)
        if (matchKey(m.name) == key)
            return &m;
    return nullptr;
}

QString FailureTaxonomy::displayName(const QString &id) const
{
    const ModeDefinition *m = find(id);
    return m ? m->name : id;
}

QString FailureTaxonomy::nextActive(const QString &id) const
{
    const QStringList active = activeIds();
    if (id.isEmpty())
        return active.value(0);
    const qsizetype at = active.indexOf(id);
    if (at < 0)
        return active.value(0);
    return active.value(at + 1);
}

int FailureTaxonomy::nextOrder() const
{
    int last = 0;
    for (const ModeDefinition &m : m_modes)
        last = std::max(last, m.order);
    return last + 1;
}

std::optional<QString> FailureTaxonomy::problemAdding(const ModeDefinition &mode) const
{
    if (mode.id.isEmpty())
        return QStringLiteral("a failure mode needs an id");
    if (mode.id != idForName(mode.id))
        return QStringLiteral("'%1' is not a mode id: use lower-case letters, digits and single hyphens (e.g. '%2')")
            .arg(mode.id, idForName(mode.id));
    if (mode.name.trimmed().isEmpty())
        return QStringLiteral("failure mode '%1' needs a name").arg(mode.id);
    for (const QString &text : {mode.id, mode.name})
        if (const ModeDefinition *clash = match(text))
            return QStringLiteral("'%1' is already failure mode '%2' (\"%3\")").arg(text, clash->id, clash->name);
    return std::nullopt;
}

void FailureTaxonomy::append(ModeDefinition mode)
{
    m_modes.push_back(std::move(mode));
}

bool FailureTaxonomy::replace(const ModeDefinition &mode)
{
    for (ModeDefinition &m : m_modes)
        if (m.id == mode.id) {
            m = mode;
            return true;
        }
    return false;
}

} // namespace failurespot
