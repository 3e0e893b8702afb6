#include "datasetwindow.h"

#include "trajectorylistmodel.h"

#include "data/dataerror.h"
#include "data/datasetsummary.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QTableView>
#include <QVBoxLayout>

namespace failurespot {

DatasetWindow::DatasetWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_model(new TrajectoryListModel(this))
    , m_proxy(new QSortFilterProxyModel(this))
    , m_table(new QTableView(this))
    , m_summary(new QLabel(this))
{
    setWindowTitle(tr("FailureSpot Workbench"));
    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(TrajectoryListModel::SortRole);
    m_table->setModel(m_proxy);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(TrajectoryListModel::KeyColumn, Qt::AscendingOrder);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(TrajectoryListModel::TaskColumn, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setText(tr("Open a rollout file (File > Open) or the pi0 LIBERO-10 folder to list "
                          "its trajectories."));

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->addWidget(m_summary);
    layout->addWidget(m_table, 1);
    setCentralWidget(central);

    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open rollout file..."), QKeySequence::Open, this, &DatasetWindow::chooseFile);
    file->addAction(tr("Open &folder..."), this, &DatasetWindow::chooseFolder);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    resize(1100, 700);
}

DatasetWindow::~DatasetWindow() = default;

bool DatasetWindow::openDataset(const QString &path)
{
    try {
        auto dataset = openRolloutDataset(path);
        const DatasetSummary s = summarize(*dataset);
        m_model->setTrajectories(dataset->trajectories());
        m_dataset = std::move(dataset);
        QString text = tr("<b>%1</b> &nbsp; %2, policy %3, H = %4, K = %5, D = %6, F = %7 &nbsp; "
                          "%8 trajectories")
                           .arg(path.toHtmlEscaped(), s.info.format, s.info.policy.isEmpty() ? tr("unknown") : s.info.policy)
                           .arg(s.info.chunkSize).arg(s.info.execSteps).arg(s.info.actionDim).arg(s.info.featureDim)
                           .arg(s.trajectories);
        if (s.withOutcome)
            text += tr(", success rate %1 %").arg(100.0 * s.successRate(), 0, 'f', 1);
        if (s.withProblems)
            text += tr(" &nbsp; <span style='color:#c0392b'>%1 with problems (hover a row)</span>").arg(s.withProblems);
        m_summary->setText(text);
        setWindowTitle(tr("%1 - FailureSpot Workbench").arg(QFileInfo(path).fileName()));
        statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
        return true;
    } catch (const DataError &e) {
        showError(e.text());
        return false;
    }
}

int DatasetWindow::trajectoryCount() const
{
    return m_model->rowCount();
}

void DatasetWindow::chooseFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open rollout file"), QString(),
                                                      tr("Rollout files (*.h5 *.hdf5 *.jsonl);;All files (*)"));
    if (!path.isEmpty())
        openDataset(path);
}

void DatasetWindow::chooseFolder()
{
    const QString path = QFileDialog::getExistingDirectory(this, tr("Open rollout folder"));
    if (!path.isEmpty())
        openDataset(path);
}

void DatasetWindow::showError(const QString &text)
{
    statusBar()->showMessage(text);
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Cannot open"), text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open(); // not exec(): the window stays usable and tests are not blocked
}

} // namespace failurespot
