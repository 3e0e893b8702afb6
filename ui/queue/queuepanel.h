#pragma once

#include "queuefilterproxy.h"

#include "store/failuretaxonomy.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QTableView;

namespace failurespot {

class QueueModel;

// The labeling queue (and, in Inspection mode, the table of every trajectory): a filter bar, the
// round's budget and a sorted table. It tracks the current trajectory by dataset index, so a
// re-rank, a re-sort or a status change moves the row but never changes the trajectory the
// annotator is working on.
class QueuePanel : public QWidget
{
    Q_OBJECT

public:
    explicit QueuePanel(QWidget *parent = nullptr);

    void setModel(QueueModel *model); // not owned
    // The mode filter offers every mode of the taxonomy (retired ones too: old labels have them).
    void setTaxonomy(const FailureTaxonomy &taxonomy);
    void setMode(QueueFilterProxy::Mode mode);
    void focusSearch();
    void setBudgetProgress(int labeled, int budget); // (0, 0) hides the budget

    void selectTrajectory(int datasetIndex);
    int currentTrajectory() const { return m_current; } // -1 = none
    // The first row, in the current order, that nobody has finished: where a returning
    // annotator resumes. False when every row is finished.
    bool selectFirstUnfinished();
    bool selectNext();     // in displayed order; false at the end
    bool selectPrevious(); // false at the top
    int nextUnlabeled() const; // after the current row, wrapping; -1 when none

    QTableView *view() const { return m_view; }
    QueueFilterProxy *proxy() const { return m_proxy; }

Q_SIGNALS:
    void currentTrajectoryChanged(int datasetIndex);

private:
    void buildFilterBar(QWidget *bar);
    void configureView();
    void applyColumnWidths();
    void applyColumnVisibility();
    void refreshTasks();
    void onCurrentRowChanged(const QModelIndex &current);
    void syncViewToCurrent();
    void selectProxyRow(int row);
    int proxyRowOfCurrent() const;
    void setCurrent(int datasetIndex);

    QueueModel *m_model = nullptr;
    QueueFilterProxy *m_proxy = nullptr;
    QTableView *m_view = nullptr;
    QComboBox *m_statusCombo = nullptr;
    QComboBox *m_taskCombo = nullptr;
    QComboBox *m_detectionCombo = nullptr;
    QComboBox *m_modeCombo = nullptr;
    QLineEdit *m_search = nullptr;
    QWidget *m_budget = nullptr;
    QLabel *m_budgetLabel = nullptr;
    QProgressBar *m_budgetBar = nullptr;
    int m_current = -1;
    bool m_columnsSized = false;
    // Rows leaving the proxy make the view move its current index to a neighbour; that is not
    // the annotator choosing another trajectory, so those moves are ignored.
    int m_structureChanging = 0;
};

} // namespace failurespot
