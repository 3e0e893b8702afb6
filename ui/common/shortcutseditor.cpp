#include "shortcutseditor.h"

#include "actionregistry.h"

#include <QAction>
#include <QHeaderView>
#include <QHBoxLayout>
#include <QKeySequenceEdit>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

namespace failurespot {

namespace {

// Readable on both the light and the dark palette.
const QColor clashColor(0xe5, 0x39, 0x35);

QString joined(const QList<QKeySequence> &keys)
{
    QStringList texts;
    for (const QKeySequence &key : keys) {
        texts.append(key.toString(QKeySequence::NativeText));
    }
    return texts.join(QStringLiteral(", "));
}

} // namespace

ShortcutsEditor::ShortcutsEditor(ActionRegistry *registry, QWidget *parent)
    : QWidget(parent)
    , m_registry(registry)
{
    m_filter = new QLineEdit(this);
    m_filter->setObjectName(QStringLiteral("shortcutFilter"));
    m_filter->setPlaceholderText(tr("Filter commands"));
    m_filter->setClearButtonEnabled(true);

    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(QStringLiteral("shortcutTable"));
    m_table->setHorizontalHeaderLabels({tr("Category"), tr("Command"), tr("Shortcut"), tr("Also"), QString()});
    m_table->verticalHeader()->hide();
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(CommandColumn, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(ShortcutColumn, QHeaderView::Interactive);
    m_table->setColumnWidth(ShortcutColumn, 160);

    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("clashMessage"));
    m_message->setWordWrap(true);
    QPalette messagePalette = m_message->palette();
    messagePalette.setColor(QPalette::WindowText, clashColor);
    m_message->setPalette(messagePalette);

    auto *resetAllButton = new QPushButton(tr("Reset all"), this);
    resetAllButton->setObjectName(QStringLiteral("resetAllShortcuts"));
    connect(resetAllButton, &QPushButton::clicked, this, &ShortcutsEditor::resetAll);
    connect(m_filter, &QLineEdit::textChanged, this, &ShortcutsEditor::filterRows);

    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_message, 1);
    bottom->addWidget(resetAllButton);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_filter);
    layout->addWidget(m_table, 1);
    layout->addLayout(bottom);

    buildRows();
    updateClashes();
}

void ShortcutsEditor::buildRows()
{
    const QStringList ids = m_registry->ids();
    m_table->setRowCount(int(ids.size()));
    for (int r = 0; r < ids.size(); ++r) {
        const QString id = ids.at(r);
        m_proposal[id] = m_registry->shortcuts(id);

        Row row;
        row.id = id;
        row.category = new QTableWidgetItem(m_registry->category(id));
        row.command = new QTableWidgetItem(commandText(id));
        row.command->setToolTip(id);
        row.also = new QTableWidgetItem;
        row.edit = new QKeySequenceEdit(m_table);
        row.edit->setObjectName(QStringLiteral("edit:") + id);
        row.edit->setClearButtonEnabled(true);
        m_table->setItem(r, CategoryColumn, row.category);
        m_table->setItem(r, CommandColumn, row.command);
        m_table->setItem(r, AlsoColumn, row.also);
        m_table->setCellWidget(r, ShortcutColumn, row.edit);

        auto *reset = new QPushButton(tr("Reset"), m_table);
        reset->setObjectName(QStringLiteral("reset:") + id);
        reset->setToolTip(tr("Restore the default: %1").arg(joined(m_registry->defaultShortcuts(id))));
        m_table->setCellWidget(r, ResetColumn, reset);

        // Recording replaces every key of the command: the editor records one sequence, and
        // keeping hidden alternatives would leave keys the user cannot see or remove.
        connect(row.edit, &QKeySequenceEdit::keySequenceChanged, this, [this, id](const QKeySequence &key) {
            setProposal(id, key.isEmpty() ? QList<QKeySequence>() : QList<QKeySequence>{key});
        });
        connect(reset, &QPushButton::clicked, this, [this, id] { resetShortcuts(id); });

        m_rows.push_back(row);
        showRow(row);
    }
    m_table->resizeColumnToContents(CategoryColumn);
}

void ShortcutsEditor::proposeShortcut(const QString &id, const QKeySequence &key)
{
    setProposal(id, key.isEmpty() ? QList<QKeySequence>() : QList<QKeySequence>{key});
}

void ShortcutsEditor::resetShortcuts(const QString &id)
{
    setProposal(id, m_registry->defaultShortcuts(id));
}

void ShortcutsEditor::resetAll()
{
    for (const Row &row : m_rows) {
        m_proposal[row.id] = m_registry->defaultShortcuts(row.id);
        showRow(row);
    }
    updateClashes();
}

QString ShortcutsEditor::clashMessage() const
{
    return m_message->text();
}

void ShortcutsEditor::commitPendingEdits()
{
    for (const Row &row : m_rows) {
        const QList<QKeySequence> &keys = m_proposal.at(row.id);
        const QKeySequence shown = keys.isEmpty() ? QKeySequence() : keys.first();
        if (row.edit->keySequence() != shown) {
            proposeShortcut(row.id, row.edit->keySequence());
        }
    }
}

void ShortcutsEditor::apply() const
{
    for (const auto &[id, keys] : m_proposal) {
        if (ActionRegistry::normalized(keys) != m_registry->shortcuts(id)) {
            m_registry->setShortcuts(id, keys);
        }
    }
}

void ShortcutsEditor::setProposal(const QString &id, const QList<QKeySequence> &keys)
{
    const auto it = m_proposal.find(id);
    if (it == m_proposal.end()) {
        return;
    }
    it->second = ActionRegistry::normalized(keys);
    for (const Row &row : m_rows) {
        if (row.id == id) {
            showRow(row);
        }
    }
    updateClashes();
}

void ShortcutsEditor::showRow(const Row &row)
{
    const QList<QKeySequence> &keys = m_proposal.at(row.id);
    {
        // Programmatic updates must not come back as user edits through keySequenceChanged.
        const QSignalBlocker blocker(row.edit);
        row.edit->setKeySequence(keys.isEmpty() ? QKeySequence() : keys.first());
    }
    row.also->setText(joined(keys.mid(1)));
}

void ShortcutsEditor::updateClashes()
{
    const std::vector<ActionRegistry::Clash> clashes = ActionRegistry::clashesIn(m_proposal);
    QSet<QString> clashing;
    QStringList lines;
    for (const ActionRegistry::Clash &clash : clashes) {
        clashing.insert(clash.first);
        clashing.insert(clash.second);
        lines.append(tr("%1 is assigned to both “%2” and “%3”.")
                         .arg(clash.key.toString(QKeySequence::NativeText), commandText(clash.first),
                              commandText(clash.second)));
    }
    for (const Row &row : m_rows) {
        const bool bad = clashing.contains(row.id);
        // No stored colour on a clean row, so it keeps following the palette when the theme changes.
        const QVariant colour = bad ? QVariant(QBrush(clashColor)) : QVariant();
        for (QTableWidgetItem *item : {row.category, row.command, row.also}) {
            item->setData(Qt::ForegroundRole, colour);
        }
        row.edit->setStyleSheet(bad ? QStringLiteral("QLineEdit { color: %1; }").arg(clashColor.name())
                                    : QString());
    }
    m_message->setText(lines.join(QLatin1Char('\n')));

    const bool hasClash = !clashes.empty();
    if (hasClash != m_hasClash) {
        m_hasClash = hasClash;
        Q_EMIT clashStateChanged(hasClash);
    }
}

void ShortcutsEditor::filterRows(const QString &text)
{
    const QString needle = text.trimmed();
    for (int r = 0; r < int(m_rows.size()); ++r) {
        const Row &row = m_rows[size_t(r)];
        const bool match = needle.isEmpty() || row.command->text().contains(needle, Qt::CaseInsensitive)
            || row.category->text().contains(needle, Qt::CaseInsensitive)
            || row.id.contains(needle, Qt::CaseInsensitive)
            || row.edit->keySequence().toString(QKeySequence::NativeText).contains(needle, Qt::CaseInsensitive);
        m_table->setRowHidden(r, !match);
    }
}

QString ShortcutsEditor::commandText(const QString &id) const
{
    const QAction *action = m_registry->action(id);
    return action ? action->text().remove(QLatin1Char('&')) : id;
}

} // namespace failurespot
