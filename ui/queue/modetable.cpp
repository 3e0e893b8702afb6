#include "modetable.h"

#include "store/annotation.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace failurespot {

namespace {

QTableWidgetItem *numberItem(double value, int decimals, const QString &suffix = {})
{
    auto *item = new QTableWidgetItem(std::isnan(value) ? QStringLiteral("—") : QString::number(value, 'f', decimals) + suffix);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

} // namespace

ModeTable::ModeTable(QWidget *parent) : QWidget(parent), m_summary(new QLabel(this)), m_table(new QTableWidget(this))
{
    m_summary->setWordWrap(true);
    m_table->setObjectName(QStringLiteral("modeTable"));
    m_table->setColumnCount(6);
    m_table->setHorizontalHeaderLabels({tr("Mode"), tr("Count"), tr("Detected"), tr("Median delay"), tr("Delay / T"), tr("AUROC")});
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setFocusPolicy(Qt::NoFocus);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->setHorizontalHeaderItem(3, new QTableWidgetItem(tr("Median delay")));
    m_table->horizontalHeaderItem(3)->setToolTip(tr("Median of detected onset minus annotated onset, in timestamps"));
    m_table->horizontalHeaderItem(5)->setToolTip(tr("Timestamp AUROC of this mode's trajectories and every success"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_summary);
    layout->addWidget(m_table, 1);
}

void ModeTable::setTaxonomy(const FailureTaxonomy &taxonomy)
{
    m_taxonomy = taxonomy;
    for (int row = 0; row < m_table->rowCount(); ++row)
        if (QTableWidgetItem *item = m_table->item(row, 0); item && item->data(Qt::UserRole).isValid())
            item->setText(m_taxonomy.displayName(item->data(Qt::UserRole).toString()));
}

void ModeTable::setMetrics(const std::vector<ModeMetrics> &metrics, const QString &summary)
{
    m_summary->setText(summary);
    m_table->setRowCount(int(metrics.size()));
    for (int row = 0; row < int(metrics.size()); ++row) {
        const ModeMetrics &m = metrics[size_t(row)];
        auto *name = new QTableWidgetItem(m_taxonomy.displayName(m.mode));
        name->setData(Qt::UserRole, m.mode); // renamed later by setTaxonomy
        m_table->setItem(row, 0, name);
        m_table->setItem(row, 1, numberItem(m.count, 0));
        m_table->setItem(row, 2, numberItem(100.0 * m.detectionRate, 0, QStringLiteral(" %")));
        m_table->setItem(row, 3, numberItem(m.medianDelay, 1));
        m_table->setItem(row, 4, numberItem(m.medianDelayNormalised, 2));
        m_table->setItem(row, 5, numberItem(m.timestampAuroc, 3));
    }
    m_table->resizeColumnsToContents();
}

} // namespace failurespot
