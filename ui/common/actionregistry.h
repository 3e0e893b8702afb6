#pragma once

#include <QKeySequence>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <vector>

class QAction;
class QWidget;

namespace failurespot {

// The one place every workbench command lives, keyed by a stable string id, so menus,
// toolbars, the shortcut editor and saved user overrides all refer to the same QAction.
class ActionRegistry : public QObject
{
    Q_OBJECT

public:
    struct Clash
    {
        QKeySequence key;
        QString first;
        QString second;
    };

    explicit ActionRegistry(QObject *parent = nullptr);
    ~ActionRegistry() override;

    // Registers a command; registering an id twice returns the existing action unchanged.
    QAction *add(const QString &id, const QString &text, const QList<QKeySequence> &defaults,
                 const QString &category);

    QAction *action(const QString &id) const;
    // For the `actions::` constants, which are plain `const char *`.
    QAction *action(const char *id) const;
    QStringList ids() const;
    QString category(const QString &id) const;

    QList<QKeySequence> defaultShortcuts(const QString &id) const;
    QList<QKeySequence> shortcuts(const QString &id) const;

    // Applies and persists under "shortcuts/<id>"; keys equal to the defaults remove the entry,
    // so a later change of a default reaches users who never customised that command.
    void setShortcuts(const QString &id, const QList<QKeySequence> &keys);
    void resetShortcuts(const QString &id);
    void resetAll();
    // Applies the saved overrides; call once after every command is registered.
    void loadOverrides();

    std::vector<Clash> clashes() const;
    static std::vector<Clash> clashesIn(const std::map<QString, QList<QKeySequence>> &proposal);

    // Window-context shortcuts only fire for actions that belong to the window.
    void addAllTo(QWidget *window) const;

    static QString settingsKey(const QString &id);
    // Drops empty and repeated sequences, keeping the first occurrence's position.
    static QList<QKeySequence> normalized(const QList<QKeySequence> &keys);

Q_SIGNALS:
    void shortcutsChanged(const QString &id);

private:
    struct Entry
    {
        QAction *action = nullptr;
        QString category;
        QList<QKeySequence> defaults;
    };

    const Entry *entry(const QString &id) const;
    void apply(const QString &id, const QList<QKeySequence> &keys);

    QStringList m_ids;
    std::map<QString, Entry> m_entries;
};

} // namespace failurespot
