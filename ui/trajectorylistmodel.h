#pragma once

#include "data/trajectory.h"

#include <QAbstractTableModel>

#include <vector>

namespace failurespot {

// The trajectories of an open dataset, one row each. Display roles are for people; SortRole
// returns raw values so a QSortFilterProxyModel sorts numbers as numbers.
class TrajectoryListModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { KeyColumn, TaskColumn, SuccessColumn, EnvStepsColumn, TimestampsColumn, CarriesColumn, ColumnCount };
    enum Role { SortRole = Qt::UserRole + 1, IndexRole };

    explicit TrajectoryListModel(QObject *parent = nullptr);

    void setTrajectories(std::vector<TrajectoryInfo> trajectories);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<TrajectoryInfo> m_trajectories;
};

} // namespace failurespot
