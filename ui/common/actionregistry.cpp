#include "actionregistry.h"

#include <QAction>
#include <QSettings>
#include <QWidget>

namespace failurespot {

ActionRegistry::ActionRegistry(QObject *parent)
    : QObject(parent)
{
}

ActionRegistry::~ActionRegistry() = default;

QAction *ActionRegistry::add(const QString &id, const QString &text,
                             const QList<QKeySequence> &defaults, const QString &category)
{
    if (const Entry *existing = entry(id)) {
        return existing->action;
    }
    auto *action = new QAction(text, this);
    action->setObjectName(id);
    action->setShortcutContext(Qt::WindowShortcut);
    Entry e;
    e.action = action;
    e.category = category;
    e.defaults = normalized(defaults);
    action->setShortcuts(e.defaults);
    m_entries.emplace(id, e);
    m_ids.append(id);
    return action;
}

QAction *ActionRegistry::action(const QString &id) const
{
    const Entry *e = entry(id);
    return e ? e->action : nullptr;
}

QAction *ActionRegistry::action(const char *id) const
{
    return action(QString::fromLatin1(id));
}

QStringList ActionRegistry::ids() const
{
    return m_ids;
}

QString ActionRegistry::category(const QString &id) const
{
    const Entry *e = entry(id);
    return e ? e->category : QString();
}

QList<QKeySequence> ActionRegistry::defaultShortcuts(const QString &id) const
{
    const Entry *e = entry(id);
    return e ? e->defaults : QList<QKeySequence>();
}

QList<QKeySequence> ActionRegistry::shortcuts(const QString &id) const
{
    const Entry *e = entry(id);
    return e ? e->action->shortcuts() : QList<QKeySequence>();
}

void ActionRegistry::setShortcuts(const QString &id, const QList<QKeySequence> &keys)
{
    const Entry *e = entry(id);
    if (!e) {
        return;
    }
    const QList<QKeySequence> clean = normalized(keys);
    QSettings settings;
    if (clean == e->defaults) {
        settings.remove(settingsKey(id));
    } else {
        QStringList texts;
        for (const QKeySequence &key : clean) {
            texts.append(key.toString(QKeySequence::PortableText));
        }
        settings.setValue(settingsKey(id), texts);
    }
    apply(id, clean);
}

void ActionRegistry::resetShortcuts(const QString &id)
{
    if (const Entry *e = entry(id)) {
        setShortcuts(id, e->defaults);
    }
}

void ActionRegistry::resetAll()
{
    for (const QString &id : std::as_const(m_ids)) {
        resetShortcuts(id);
    }
}

void ActionRegistry::loadOverrides()
{
    QSettings settings;
    for (const QString &id : std::as_const(m_ids)) {
        const QString key = settingsKey(id);
        if (!settings.contains(key)) {
            continue;
        }
        // An empty list is stored as an invalid variant; it still means "no shortcut at all".
        QList<QKeySequence> keys;
        const QStringList texts = settings.value(key).toStringList();
        for (const QString &text : texts) {
            keys.append(QKeySequence::fromString(text, QKeySequence::PortableText));
        }
        apply(id, normalized(keys));
    }
}

std::vector<ActionRegistry::Clash> ActionRegistry::clashes() const
{
    std::map<QString, QList<QKeySequence>> current;
    for (const auto &[id, e] : m_entries) {
        current.emplace(id, e.action->shortcuts());
    }
    return clashesIn(current);
}

std::vector<ActionRegistry::Clash>
ActionRegistry::clashesIn(const std::map<QString, QList<QKeySequence>> &proposal)
{
    // Each key remembers the first command that claimed it; every later claimant is a clash
    // with that one, so three commands on one key give two clashes, both naming the first.
    std::map<QString, QString> owner;
    std::vector<Clash> result;
    for (const auto &[id, keys] : proposal) {
        for (const QKeySequence &key : normalized(keys)) {
            const QString text = key.toString(QKeySequence::PortableText);
            const auto [it, inserted] = owner.emplace(text, id);
            if (!inserted) {
                result.push_back(Clash{key, it->second, id});
            }
        }
    }
    return result;
}

void ActionRegistry::addAllTo(QWidget *window) const
{
    for (const QString &id : m_ids) {
        window->addAction(m_entries.at(id).action);
    }
}

QString ActionRegistry::settingsKey(const QString &id)
{
    return QStringLiteral("shortcuts/") + id;
}

QList<QKeySequence> ActionRegistry::normalized(const QList<QKeySequence> &keys)
{
    QList<QKeySequence> result;
    for (const QKeySequence &key : keys) {
        if (!key.isEmpty() && !result.contains(key)) {
            result.append(key);
        }
    }
    return result;
}

const ActionRegistry::Entry *ActionRegistry::entry(const QString &id) const
{
    const auto it = m_entries.find(id);
    return it == m_entries.end() ? nullptr : &it->second;
}

void ActionRegistry::apply(const QString &id, const QList<QKeySequence> &keys)
{
    QAction *a = m_entries.at(id).action;
    if (a->shortcuts() == keys) {
        return;
    }
    a->setShortcuts(keys);
    Q_EMIT shortcutsChanged(id);
}

} // namespace failurespot
