#include "trajectorylistmodel.h"

#include <QStringList>

namespace failurespot {

namespace {

QString carries(const TrajectoryInfo &t)
{
    QStringList parts;
    if (t.hasFeatures)
        parts << TrajectoryListModel::tr("features");
    if (t.hasChunks)
        parts << TrajectoryListModel::tr("chunks");
    if (t.hasActions)
        parts << TrajectoryListModel::tr("actions");
    if (t.frameSource == FrameSource::InFile)
        parts << TrajectoryListModel::tr("frames");
    if (t.frameSource == FrameSource::ExternalVideo)
        parts << TrajectoryListModel::tr("video");
    if (!t.problems.isEmpty())
        parts << TrajectoryListModel::tr("PROBLEM");
    return parts.join(QStringLiteral(", "));
}

} // namespace

TrajectoryListModel::TrajectoryListModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void TrajectoryListModel::setTrajectories(std::vector<TrajectoryInfo> trajectories)
{
    beginResetModel();
    m_trajectories = std::move(trajectories);
    endResetModel();
}

int TrajectoryListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_trajectories.size());
}

int TrajectoryListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant TrajectoryListModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const TrajectoryInfo &t = m_trajectories[size_t(index.row())];
    if (role == IndexRole)
        return t.index;
    if (role == Qt::ToolTipRole) {
        QStringList lines = t.problems + t.notes;
        return lines.isEmpty() ? QVariant() : QVariant(lines.join(u'\n'));
    }
    const bool sort = role == SortRole;
    if (role != Qt::DisplayRole && !sort)
        return {};
    switch (Column(index.column())) {
    case KeyColumn: return sort ? QVariant(t.index) : QVariant(t.key);
    case TaskColumn:
        return sort ? QVariant(t.taskId)
                    : QVariant(t.taskId >= 0 ? QStringLiteral("%1  %2").arg(t.taskId).arg(t.task) : t.task);
    case SuccessColumn:
        if (!t.hasSuccess)
            return sort ? QVariant(-1) : QVariant(tr("unknown"));
        return sort ? QVariant(int(t.success)) : QVariant(t.success ? tr("success") : tr("failure"));
    case EnvStepsColumn: return t.numSamples;
    case TimestampsColumn: return t.numTimestamps;
    case CarriesColumn: return carries(t);
    case ColumnCount: break;
    }
    return {};
}

QVariant TrajectoryListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (Column(section)) {
    case KeyColumn: return tr("Trajectory");
    case TaskColumn: return tr("Task");
    case SuccessColumn: return tr("Outcome");
    case EnvStepsColumn: return tr("Env steps");
    case TimestampsColumn: return tr("Timestamps");
    case CarriesColumn: return tr("Carries");
    case ColumnCount: break;
    }
    return {};
}

} // namespace failurespot
