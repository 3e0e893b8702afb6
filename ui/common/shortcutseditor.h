#pragma once

#include <QKeySequence>
#include <QList>
#include <QString>
#include <QWidget>

#include <map>
#include <vector>

class QKeySequenceEdit;
class QLabel;
class QLineEdit;
class QTableWidget;
class QTableWidgetItem;

namespace failurespot {

class ActionRegistry;

// The "Shortcuts" page of the preferences: edits a proposal, never the registry, so a clash
// can be shown and fixed before anything is applied; apply() writes the proposal back.
class ShortcutsEditor : public QWidget
{
    Q_OBJECT

public:
    enum Column { CategoryColumn, CommandColumn, ShortcutColumn, AlsoColumn, ResetColumn, ColumnCount };

    explicit ShortcutsEditor(ActionRegistry *registry, QWidget *parent = nullptr);

    // Replaces every key of the command with this one (an empty key removes them all).
    void proposeShortcut(const QString &id, const QKeySequence &key);
    void resetShortcuts(const QString &id);
    void resetAll();

    std::map<QString, QList<QKeySequence>> proposal() const { return m_proposal; }
    bool hasClash() const { return m_hasClash; }
    QString clashMessage() const;
    // QKeySequenceEdit reports a recording only a second after the last key; OK must not lose
    // a key pressed just before it, so the dialog takes what the editors show first.
    void commitPendingEdits();
    // Sets the registry's shortcuts of every command whose proposal differs.
    void apply() const;

Q_SIGNALS:
    void clashStateChanged(bool hasClash);

private:
    struct Row
    {
        QString id;
        QTableWidgetItem *category = nullptr;
        QTableWidgetItem *command = nullptr;
        QTableWidgetItem *also = nullptr;
        QKeySequenceEdit *edit = nullptr;
    };

    void buildRows();
    void setProposal(const QString &id, const QList<QKeySequence> &keys);
    void showRow(const Row &row);
    void updateClashes();
    void filterRows(const QString &text);
    QString commandText(const QString &id) const;

    ActionRegistry *m_registry = nullptr;
    QLineEdit *m_filter = nullptr;
    QTableWidget *m_table = nullptr;
    QLabel *m_message = nullptr;
    std::vector<Row> m_rows;
    std::map<QString, QList<QKeySequence>> m_proposal;
    bool m_hasClash = false;
};

} // namespace failurespot
