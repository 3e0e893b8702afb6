#pragma once

#include <QMainWindow>

#include <memory>

class QLabel;
class QSortFilterProxyModel;
class QTableView;

namespace failurespot {

class RolloutDataset;
class TrajectoryListModel;

// The first window: opens a rollout file or folder and lists its trajectories. The annotation
// workbench replaces its central area in a later stage; this class only hosts and wires.
class DatasetWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit DatasetWindow(QWidget *parent = nullptr);
    ~DatasetWindow() override;

    // Returns false (and shows the error in the window) when the data cannot be opened.
    bool openDataset(const QString &path);
    int trajectoryCount() const;

private:
    void chooseFile();
    void chooseFolder();
    void showError(const QString &text);

    std::unique_ptr<RolloutDataset> m_dataset;
    TrajectoryListModel *m_model = nullptr;
    QSortFilterProxyModel *m_proxy = nullptr;
    QTableView *m_table = nullptr;
    QLabel *m_summary = nullptr;
};

} // namespace failurespot
