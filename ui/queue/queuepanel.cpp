#include "queuepanel.h"

#include "queuemodel.h"

#include "store/workassignment.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QTableView>
#include <QVBoxLayout>

namespace failurespot {

namespace {

constexpr AnnotationStatus kStatuses[] = {AnnotationStatus::Unlabeled, AnnotationStatus::Labeled,
                                          AnnotationStatus::Skipped, AnnotationStatus::Unclear,
                                          AnnotationStatus::NeedsReview};
constexpr DetectionOutcome kOutcomes[] = {DetectionOutcome::Unknown,     DetectionOutcome::CorrectSilence,
                                          DetectionOutcome::FalseAlarm,  DetectionOutcome::MissedFailure,
                                          DetectionOutcome::EarlyOnset,  DetectionOutcome::LateOnset,
                                          DetectionOutcome::OnTime};

} // namespace

QueuePanel::QueuePanel(QWidget *parent) : QWidget(parent), m_proxy(new QueueFilterProxy(this)), m_view(new QTableView(this))
{
    // The "about to" handlers are connected before the view sees the proxy and the "done" ones
    // after, so the view's and selection model's own reactions (moving the current index to a
    // neighbour, clearing it on reset) happen while their currentRowChanged is ignored.
    const auto enter = [this] { ++m_structureChanging; };
    const auto leave = [this] {
        --m_structureChanging;
        syncViewToCurrent();
    };
    connect(m_proxy, &QAbstractItemModel::rowsAboutToBeRemoved, this, enter);
    connect(m_proxy, &QAbstractItemModel::layoutAboutToBeChanged, this, enter);
    connect(m_proxy, &QAbstractItemModel::modelAboutToBeReset, this, enter);

    m_view->setModel(m_proxy);
    configureView();
    connect(m_view->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) { onCurrentRowChanged(current); });

    connect(m_proxy, &QAbstractItemModel::rowsRemoved, this, leave);
    connect(m_proxy, &QAbstractItemModel::layoutChanged, this, leave);
    connect(m_proxy, &QAbstractItemModel::modelReset, this, [this] {
        --m_structureChanging;
        refreshTasks();
        if (m_current >= 0 && (!m_model || m_model->rowOfIndex(m_current) < 0))
            setCurrent(-1);
        syncViewToCurrent();
    });
    connect(m_proxy, &QAbstractItemModel::rowsInserted, this, [this] { syncViewToCurrent(); });

    auto *bar = new QWidget(this);
    buildFilterBar(bar);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    layout->addWidget(bar);
    layout->addWidget(m_view, 1);
    setMode(QueueFilterProxy::Mode::Queue);
}

void QueuePanel::setTaxonomy(const FailureTaxonomy &taxonomy)
{
    const QString current = m_modeCombo->currentData().toString();
    const QSignalBlocker blocker(m_modeCombo); // the filter stays as it is unless its mode is gone
    m_modeCombo->clear();
    m_modeCombo->addItem(tr("All modes"), QString());
    for (const ModeDefinition &m : taxonomy.modes())
        m_modeCombo->addItem(m.retired ? tr("%1 (retired)").arg(m.name) : m.name, m.id);
    m_modeCombo->setCurrentIndex(std::max(0, m_modeCombo->findData(current)));
    if (m_modeCombo->currentData().toString() != current)
        m_proxy->setModeFilter(QString());
    if (m_model)
        m_model->setTaxonomy(taxonomy);
}

void QueuePanel::buildFilterBar(QWidget *bar)
{
    m_search = new QLineEdit(bar);
    m_search->setObjectName(QStringLiteral("queueSearch"));
    m_search->setPlaceholderText(tr("Search trajectories"));
    m_search->setClearButtonEnabled(true);
    m_search->setMinimumWidth(fontMetrics().horizontalAdvance(QLatin1Char('0')) * 16);
    connect(m_search, &QLineEdit::textChanged, m_proxy, &QueueFilterProxy::setSearchText);

    m_statusCombo = new QComboBox(bar);
    m_statusCombo->setObjectName(QStringLiteral("statusFilter"));
    m_statusCombo->addItem(tr("All statuses"), -1);
    for (AnnotationStatus s : kStatuses)
        m_statusCombo->addItem(statusName(s), int(s));
    connect(m_statusCombo, &QComboBox::currentIndexChanged, this, [this] {
        const int v = m_statusCombo->currentData().toInt();
        m_proxy->setStatusFilter(v < 0 ? std::nullopt : std::optional(AnnotationStatus(v)));
    });

    m_taskCombo = new QComboBox(bar);
    m_taskCombo->setObjectName(QStringLiteral("taskFilter"));
    // Task instructions are sentences; the combo stays narrow and the popup shows them whole.
    m_taskCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_taskCombo->setMinimumContentsLength(12);
    m_taskCombo->addItem(tr("All tasks"), QString());
    connect(m_taskCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_proxy->setTaskFilter(m_taskCombo->currentData().toString()); });

    m_modeCombo = new QComboBox(bar);
    m_modeCombo->setObjectName(QStringLiteral("modeFilter"));
    setTaxonomy(FailureTaxonomy::builtIn());
    m_modeCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_modeCombo->setMinimumContentsLength(10);
    connect(m_modeCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_proxy->setModeFilter(m_modeCombo->currentData().toString()); });

    m_detectionCombo = new QComboBox(bar);
    m_detectionCombo->setObjectName(QStringLiteral("detectionFilter"));
    m_detectionCombo->addItem(tr("All outcomes"), -1);
    for (DetectionOutcome o : kOutcomes)
        m_detectionCombo->addItem(detectionOutcomeName(o), int(o));
    // Long names elide instead of widening the side panel (and with it the window).
    m_detectionCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_detectionCombo->setMinimumContentsLength(10);
    connect(m_detectionCombo, &QComboBox::currentIndexChanged, this, [this] {
        const int v = m_detectionCombo->currentData().toInt();
        m_proxy->setDetectionFilter(v < 0 ? std::nullopt : std::optional(DetectionOutcome(v)));
    });

    m_budget = new QWidget(bar);
    m_budgetLabel = new QLabel(m_budget);
    m_budgetLabel->setObjectName(QStringLiteral("budgetLabel"));
    m_budgetBar = new QProgressBar(m_budget);
    m_budgetBar->setObjectName(QStringLiteral("budgetBar"));
    m_budgetBar->setTextVisible(false);
    m_budgetBar->setMaximumWidth(100);
    m_budgetBar->setMaximumHeight(m_budgetLabel->fontMetrics().height());
    auto *budgetLayout = new QHBoxLayout(m_budget);
    budgetLayout->setContentsMargins(0, 0, 0, 0);
    budgetLayout->addWidget(m_budgetLabel);
    budgetLayout->addWidget(m_budgetBar);
    m_budget->hide();

    // Two rows, so the side panel stays narrow: the filters every mode has, then the inspection
    // filters and the round's budget.
    auto *layout = new QGridLayout(bar);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_search, 0, 0);
    layout->addWidget(m_statusCombo, 0, 1);
    layout->addWidget(m_taskCombo, 0, 2);
    layout->addWidget(m_detectionCombo, 1, 0);
    layout->addWidget(m_modeCombo, 1, 1);
    layout->addWidget(m_budget, 1, 2, Qt::AlignRight);
    layout->setColumnStretch(0, 2);
    layout->setColumnStretch(2, 1);
}

void QueuePanel::configureView()
{
    m_view->setObjectName(QStringLiteral("queueView"));
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setAlternatingRowColors(true);
    m_view->setWordWrap(false);
    m_view->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);

    const int line = fontMetrics().height();
    QHeaderView *rows = m_view->verticalHeader();
    rows->hide();
    rows->setMinimumSectionSize(line + 2);
    rows->setDefaultSectionSize(line + 6);

    QHeaderView *header = m_view->horizontalHeader();
    header->setHighlightSections(false);
    header->setStretchLastSection(false);
    header->setSectionResizeMode(QHeaderView::Interactive);
    // The header's own default is descending on column 0; the queue reads best rank 1 first.
    header->setSortIndicator(QueueModel::RankColumn, Qt::AscendingOrder);
    m_view->setSortingEnabled(true);
}

void QueuePanel::applyColumnWidths()
{
    // The header has no sections before a model with columns is set; afterwards the widths are
    // the user's to change and survive later resets.
    QHeaderView *header = m_view->horizontalHeader();
    if (m_columnsSized || header->count() != QueueModel::ColumnCount)
        return;
    m_columnsSized = true;
    const int ch = fontMetrics().horizontalAdvance(QLatin1Char('0'));
    const int widths[QueueModel::ColumnCount] = {4, 5, 9, 20, 7, 5, 5, 6, 11, 8, 15, 6, 6, 22};
    for (int c = 0; c < QueueModel::ColumnCount; ++c)
        header->resizeSection(c, widths[c] * ch + 16);
    // Instructions are long: they elide, with the whole text in the tooltip, so the status and
    // U columns stay in view in a narrow side panel.
    header->setStretchLastSection(true);
}

void QueuePanel::setModel(QueueModel *model)
{
    if (model == m_model)
        return;
    m_model = model;
    m_proxy->setSourceModel(model); // resets the proxy, which refreshes tasks and the current row
    applyColumnWidths();
    applyColumnVisibility(); // hiding needs the header's sections, which exist only now
}

void QueuePanel::setMode(QueueFilterProxy::Mode mode)
{
    m_proxy->setMode(mode);
    m_detectionCombo->setVisible(mode == QueueFilterProxy::Mode::Inspection);
    m_modeCombo->setVisible(mode == QueueFilterProxy::Mode::Inspection);
    applyColumnVisibility();
}

void QueuePanel::applyColumnVisibility()
{
    // The detector's verdict stays out of the annotators' view so it cannot anchor their labels.
    const bool inspection = m_proxy->mode() == QueueFilterProxy::Mode::Inspection;
    for (int c : {QueueModel::DetectionColumn, QueueModel::DetectedOnsetColumn, QueueModel::AnnotatedOnsetColumn,
                  QueueModel::ModeColumn})
        m_view->setColumnHidden(c, !inspection);
    // One dataset is one policy: the column only earns its width when comparing in inspection.
    m_view->setColumnHidden(QueueModel::PolicyColumn, !inspection);
}

void QueuePanel::focusSearch()
{
    m_search->setFocus(Qt::ShortcutFocusReason);
    m_search->selectAll();
}

void QueuePanel::setBudgetProgress(int labeled, int budget)
{
    if (budget <= 0) {
        m_budget->hide();
        return;
    }
    m_budgetLabel->setText(tr("%1 of %2 labeled this round").arg(labeled).arg(budget));
    m_budgetBar->setRange(0, budget);
    m_budgetBar->setValue(qBound(0, labeled, budget));
    m_budget->show();
}

void QueuePanel::refreshTasks()
{
    const QString selected = m_taskCombo->currentData().toString();
    const QSignalBlocker blocker(m_taskCombo);
    m_taskCombo->clear();
    m_taskCombo->addItem(tr("All tasks"), QString());
    if (m_model) {
        for (const QString &task : m_model->tasks()) {
            m_taskCombo->addItem(task, task);
            m_taskCombo->setItemData(m_taskCombo->count() - 1, task, Qt::ToolTipRole);
        }
    }
    const int keep = m_taskCombo->findData(selected);
    m_taskCombo->setCurrentIndex(keep < 0 ? 0 : keep);
    m_proxy->setTaskFilter(m_taskCombo->currentData().toString());
}

void QueuePanel::onCurrentRowChanged(const QModelIndex &current)
{
    if (m_structureChanging > 0 || !current.isValid())
        return;
    setCurrent(current.data(QueueModel::IndexRole).toInt());
}

void QueuePanel::setCurrent(int datasetIndex)
{
    if (datasetIndex == m_current)
        return;
    m_current = datasetIndex;
    Q_EMIT currentTrajectoryChanged(datasetIndex);
}

int QueuePanel::proxyRowOfCurrent() const
{
    if (!m_model || m_current < 0)
        return -1;
    const int sourceRow = m_model->rowOfIndex(m_current);
    if (sourceRow < 0)
        return -1;
    return m_proxy->mapFromSource(m_model->index(sourceRow, 0)).row();
}

void QueuePanel::syncViewToCurrent()
{
    if (m_structureChanging > 0)
        return;
    QItemSelectionModel *selection = m_view->selectionModel();
    const int row = proxyRowOfCurrent();
    ++m_structureChanging;
    if (row >= 0) {
        const int column = qMax(0, m_view->currentIndex().column());
        const QModelIndex index = m_proxy->index(row, column);
        if (m_view->currentIndex().row() != row || !selection->isRowSelected(row))
            selection->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        m_view->scrollTo(index);
    } else if (selection->currentIndex().isValid() || selection->hasSelection()) {
        // The current trajectory is filtered out: highlight nothing rather than a neighbour.
        selection->clear();
    }
    --m_structureChanging;
}

void QueuePanel::selectTrajectory(int datasetIndex)
{
    if (datasetIndex >= 0 && (!m_model || m_model->rowOfIndex(datasetIndex) < 0))
        return;
    const bool changed = datasetIndex != m_current;
    m_current = datasetIndex;
    syncViewToCurrent();
    if (changed)
        Q_EMIT currentTrajectoryChanged(datasetIndex);
}

void QueuePanel::selectProxyRow(int row)
{
    selectTrajectory(m_proxy->index(row, 0).data(QueueModel::IndexRole).toInt());
}

bool QueuePanel::selectNext()
{
    const int row = proxyRowOfCurrent();
    const int target = row < 0 ? 0 : row + 1;
    if (target >= m_proxy->rowCount())
        return false;
    selectProxyRow(target);
    return true;
}

bool QueuePanel::selectFirstUnfinished()
{
    for (int row = 0; row < m_proxy->rowCount(); ++row) {
        const QModelIndex index = m_proxy->index(row, 0);
        if (!isFinished(AnnotationStatus(index.data(QueueModel::StatusRole).toInt()))) {
            selectProxyRow(row);
            return true;
        }
    }
    return false;
}

bool QueuePanel::selectPrevious()
{
    const int row = proxyRowOfCurrent();
    if (row == 0 || m_proxy->rowCount() == 0)
        return false;
    selectProxyRow(row < 0 ? 0 : row - 1);
    return true;
}

int QueuePanel::nextUnlabeled() const
{
    const int n = m_proxy->rowCount();
    const int row = proxyRowOfCurrent();
    // From the current row onwards, wrapping; without a visible current row, from the top.
    for (int k = row < 0 ? 0 : 1; k < n; ++k) {
        const QModelIndex index = m_proxy->index(row < 0 ? k : (row + k) % n, 0);
        if (index.data(QueueModel::StatusRole).toInt() == int(AnnotationStatus::Unlabeled))
            return index.data(QueueModel::IndexRole).toInt();
    }
    return -1;
}

} // namespace failurespot
