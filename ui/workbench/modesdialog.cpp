#include "modesdialog.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace failurespot {

namespace {

enum Column { IdColumn, NameColumn, DescriptionColumn, StateColumn, ColumnCount };

} // namespace

ModesDialog::ModesDialog(const FailureTaxonomy &taxonomy, Apply apply, QWidget *parent)
    : QDialog(parent)
    , m_apply(std::move(apply))
    , m_table(new QTableWidget(0, ColumnCount, this))
    , m_rename(new QPushButton(tr("Rename…"), this))
    , m_retire(new QPushButton(tr("Retire"), this))
    , m_error(new QLabel(this))
{
    setWindowTitle(tr("Failure modes"));
    m_table->setHorizontalHeaderLabels({tr("Id"), tr("Name"), tr("Description"), tr("State")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: palette(link)"));

    auto *add = new QPushButton(tr("Add…"), this);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(m_rename);
    buttons->addWidget(m_retire);
    buttons->addStretch(1);
    auto *close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("The label database's failure modes; F cycles the active ones in this order. "
                                    "A retired mode stays on the labels that have it."), this));
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
    layout->addWidget(m_error);
    layout->addWidget(close);
    connect(add, &QPushButton::clicked, this, &ModesDialog::askToAdd);
    connect(m_rename, &QPushButton::clicked, this, &ModesDialog::askToRename);
    connect(m_retire, &QPushButton::clicked, this, &ModesDialog::toggleRetired);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &ModesDialog::updateButtons);
    setTaxonomy(taxonomy);
    resize(640, 360);
}

void ModesDialog::setTaxonomy(const FailureTaxonomy &taxonomy)
{
    const QString selected = selectedMode();
    m_taxonomy = taxonomy;
    m_table->setRowCount(int(taxonomy.modes().size()));
    int row = 0;
    for (const ModeDefinition &m : taxonomy.modes()) {
        const QStringList cells = {m.id, m.name, m.description, m.retired ? tr("retired") : tr("active")};
        for (int c = 0; c < ColumnCount; ++c)
            m_table->setItem(row, c, new QTableWidgetItem(cells[c]));
        if (m.id == selected)
            m_table->selectRow(row);
        ++row;
    }
    updateButtons();
}

QString ModesDialog::selectedMode() const
{
    const QList<QTableWidgetItem *> items = m_table->selectedItems();
    return items.isEmpty() ? QString() : m_table->item(items.first()->row(), IdColumn)->text();
}

bool ModesDialog::request(const ModeChange &change)
{
    const QString error = m_apply(change);
    m_error->setText(error);
    return error.isEmpty();
}

void ModesDialog::askToAdd()
{
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Add a failure mode"), tr("Name (as annotators read it):"), QLineEdit::Normal,
                                               QString(), &ok);
    if (!ok || name.trimmed().isEmpty())
        return;
    const QString id = QInputDialog::getText(this, tr("Add a failure mode"), tr("Id (stored with the labels and exported):"),
                                             QLineEdit::Normal, FailureTaxonomy::idForName(name), &ok);
    if (!ok)
        return;
    const QString description = QInputDialog::getText(this, tr("Add a failure mode"), tr("Description (optional):"),
                                                      QLineEdit::Normal, QString(), &ok);
    if (ok)
        request({ModeChange::Add, id.trimmed(), name.trimmed(), description.trimmed()});
}

void ModesDialog::askToRename()
{
    const ModeDefinition *m = m_taxonomy.find(selectedMode());
    if (!m)
        return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename a failure mode"), tr("New name of '%1':").arg(m->id), QLineEdit::Normal,
                                               m->name, &ok);
    if (ok)
        request({ModeChange::Rename, m->id, name.trimmed(), QString()});
}

void ModesDialog::toggleRetired()
{
    if (const ModeDefinition *m = m_taxonomy.find(selectedMode()))
        request({m->retired ? ModeChange::Restore : ModeChange::Retire, m->id, QString(), QString()});
}

void ModesDialog::updateButtons()
{
    const ModeDefinition *m = m_taxonomy.find(selectedMode());
    m_rename->setEnabled(m);
    m_retire->setEnabled(m);
    m_retire->setText(m && m->retired ? tr("Restore") : tr("Retire"));
}

} // namespace failurespot
