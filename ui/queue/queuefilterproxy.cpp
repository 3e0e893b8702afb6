#include "queuefilterproxy.h"

#include "queuemodel.h"

namespace failurespot {

namespace {

// Qt's collator compares plainly in the C locale (common in containers and CI) and ignores
// numeric mode there, so that case falls back to English collation.
QLocale collationLocale()
{
    const QLocale system;
    return system.language() == QLocale::C ? QLocale(QLocale::English, QLocale::UnitedStates) : system;
}

// Stores a filter's new value; false when it is the value already set, so a setter refilters
// (a reset of every view on the proxy) only on a real change.
template <typename T>
bool replaceFilterValue(T &filter, const T &value)
{
    if (filter == value)
        return false;
    filter = value;
    return true;
}

} // namespace

QueueFilterProxy::QueueFilterProxy(QObject *parent) : QSortFilterProxyModel(parent), m_collator(collationLocale())
{
    m_collator.setNumericMode(true); // "traj_2" before "traj_10"
    m_collator.setCaseSensitivity(Qt::CaseInsensitive);
    setSortRole(QueueModel::SortRole);
    setDynamicSortFilter(true);
    sort(QueueModel::RankColumn, Qt::AscendingOrder);
}

void QueueFilterProxy::setMode(Mode mode)
{
    if (replaceFilterValue(m_mode, mode))
        invalidateFilter();
}

void QueueFilterProxy::setStatusFilter(std::optional<AnnotationStatus> status)
{
    if (replaceFilterValue(m_status, status))
        invalidateFilter();
}

void QueueFilterProxy::setTaskFilter(const QString &task)
{
    if (replaceFilterValue(m_task, task))
        invalidateFilter();
}

void QueueFilterProxy::setSearchText(const QString &text)
{
    if (replaceFilterValue(m_search, text.trimmed()))
        invalidateFilter();
}

// The detection and mode filters have no effect in Queue mode, so the visible rows cannot
// change there.
void QueueFilterProxy::setDetectionFilter(std::optional<DetectionOutcome> outcome)
{
    if (replaceFilterValue(m_detection, outcome) && m_mode == Mode::Inspection)
        invalidateFilter();
}

void QueueFilterProxy::setModeFilter(const QString &mode)
{
    if (replaceFilterValue(m_modeFilter, mode) && m_mode == Mode::Inspection)
        invalidateFilter();
}

bool QueueFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const
{
    const auto *model = qobject_cast<const QueueModel *>(sourceModel());
    if (!model || sourceParent.isValid())
        return QSortFilterProxyModel::filterAcceptsRow(sourceRow, sourceParent);
    const QueueRow &r = model->row(sourceRow);
    if (m_mode == Mode::Inspection && m_detection && r.detection != *m_detection)
        return false;
    if (m_mode == Mode::Inspection && !m_modeFilter.isEmpty() && (r.mode.isEmpty() ? r.suggestedMode : r.mode) != m_modeFilter)
        return false;
    if (m_status && r.status != *m_status)
        return false;
    if (!m_task.isEmpty() && r.task != m_task)
        return false;
    if (!m_search.isEmpty() && !r.key.contains(m_search, Qt::CaseInsensitive) &&
        !r.task.contains(m_search, Qt::CaseInsensitive) && !r.annotator.contains(m_search, Qt::CaseInsensitive))
        return false;
    return true;
}

bool QueueFilterProxy::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    const QVariant l = left.data(sortRole());
    const QVariant r = right.data(sortRole());
    const bool lMissing = !l.isValid();
    const bool rMissing = !r.isValid();
    // In descending order the view shows "greater" rows first, so a missing value has to compare
    // as the smallest there to stay at the bottom.
    if (lMissing || rMissing) {
        if (lMissing == rMissing)
            return false;
        const bool descending = sortOrder() == Qt::DescendingOrder;
        return lMissing ? descending : !descending;
    }
    if (l.typeId() == QMetaType::QString || r.typeId() == QMetaType::QString)
        return m_collator.compare(l.toString(), r.toString()) < 0;
    if (l.typeId() == QMetaType::Double || r.typeId() == QMetaType::Double)
        return l.toDouble() < r.toDouble();
    return l.toLongLong() < r.toLongLong();
}

} // namespace failurespot
