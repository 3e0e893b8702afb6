#include "queuemodel.h"

#include "active/queueranking.h"

#include <QColor>

#include <cmath>

namespace failurespot {

namespace {

const QString kNone = QStringLiteral("\u2014");

QString onsetText(int t) { return t < 0 ? kNone : QString::number(t); }

QVariant onsetSort(int t) { return t < 0 ? QVariant() : QVariant(t); }

// Mid-saturation colours: they keep enough contrast against both a light and a dark base, and
// the status text next to them carries the meaning for anyone who cannot tell them apart.
QVariant statusColor(AnnotationStatus status)
{
    switch (status) {
    case AnnotationStatus::Labeled: return QColor(0x2e, 0xa0, 0x4f);
    case AnnotationStatus::Skipped: return QColor(0x8c, 0x8c, 0x8c);
    case AnnotationStatus::Unclear: return QColor(0xe0, 0x8a, 0x1e);
    case AnnotationStatus::NeedsReview: return QColor(0xd9, 0x3f, 0x3f);
    case AnnotationStatus::Unlabeled: break;
    }
    return {};
}

} // namespace

QueueModel::QueueModel(QObject *parent) : QAbstractTableModel(parent) {}

bool QueueModel::sameRow(const QueueRow &a, const QueueRow &b)
{
    const bool sameU = (std::isnan(a.uncertainty) && std::isnan(b.uncertainty)) || a.uncertainty == b.uncertainty;
    return sameU && a.index == b.index && a.key == b.key && a.task == b.task && a.policy == b.policy &&
           a.success == b.success && a.length == b.length && a.rank == b.rank && a.audit == b.audit &&
           a.status == b.status && a.annotator == b.annotator && a.detection == b.detection &&
           a.detectedOnset == b.detectedOnset && a.annotatedOnset == b.annotatedOnset && a.mode == b.mode &&
           a.suggestedMode == b.suggestedMode;
}

bool QueueModel::isActive(const QString &mode) const
{
    const ModeDefinition *m = mode.isEmpty() ? nullptr : m_taxonomy.find(mode);
    return m && !m->retired;
}

void QueueModel::setTaxonomy(const FailureTaxonomy &taxonomy)
{
    m_taxonomy = taxonomy;
    if (!m_rows.empty())
        Q_EMIT dataChanged(index(0, ModeColumn), index(int(m_rows.size()) - 1, ModeColumn), {Qt::DisplayRole});
}

void QueueModel::setRows(std::vector<QueueRow> rows)
{
    bool sameIdentity = rows.size() == m_rows.size();
    for (size_t i = 0; sameIdentity && i < rows.size(); ++i)
        sameIdentity = rows[i].index == m_rows[i].index;

    if (!sameIdentity) {
        beginResetModel();
        m_rows = std::move(rows);
        rebuildLookup();
        endResetModel();
        return;
    }

    // One dataChanged per run of consecutive changed rows: a re-rank typically touches most rows,
    // and one signal per run keeps the proxy from re-sorting once per row.
    const int n = int(rows.size());
    int runStart = -1;
    for (int i = 0; i <= n; ++i) {
        const bool changed = i < n && !sameRow(rows[size_t(i)], m_rows[size_t(i)]);
        if (changed) {
            m_rows[size_t(i)] = std::move(rows[size_t(i)]);
            if (runStart < 0)
                runStart = i;
        } else if (runStart >= 0) {
            Q_EMIT dataChanged(index(runStart, 0), index(i - 1, ColumnCount - 1));
            runStart = -1;
        }
    }
}

void QueueModel::updateRow(const QueueRow &row)
{
    const int r = rowOfIndex(row.index);
    if (r < 0 || sameRow(m_rows[size_t(r)], row))
        return;
    m_rows[size_t(r)] = row;
    Q_EMIT dataChanged(index(r, 0), index(r, ColumnCount - 1));
}

int QueueModel::rowOfIndex(int datasetIndex) const { return m_rowOfIndex.value(datasetIndex, -1); }

const QueueRow &QueueModel::row(int row) const { return m_rows.at(size_t(row)); }

QStringList QueueModel::tasks() const
{
    QStringList result;
    for (const QueueRow &r : m_rows)
        if (!r.task.isEmpty() && !result.contains(r.task))
            result.append(r.task);
    result.sort(Qt::CaseInsensitive);
    return result;
}

void QueueModel::rebuildLookup()
{
    m_rowOfIndex.clear();
    m_rowOfIndex.reserve(qsizetype(m_rows.size()));
    for (size_t i = 0; i < m_rows.size(); ++i)
        m_rowOfIndex.insert(m_rows[i].index, int(i));
}

int QueueModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : int(m_rows.size()); }

int QueueModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant QueueModel::displayValue(const QueueRow &r, int column) const
{
    switch (Column(column)) {
    case RankColumn: return r.rank > 0 ? QString::number(r.rank) : kNone;
    case AuditColumn: return r.audit ? tr("audit") : QString();
    case TrajectoryColumn: return r.key;
    case TaskColumn: return r.task;
    case PolicyColumn: return r.policy;
    case SuccessColumn: return !r.success ? QStringLiteral("?") : *r.success ? tr("yes") : tr("no");
    case LengthColumn: return r.length;
    case UncertaintyColumn: return std::isnan(r.uncertainty) ? kNone : QString::number(r.uncertainty, 'f', 3);
    case StatusColumn: return statusName(r.status);
    case AnnotatorColumn: return r.annotator;
    case DetectionColumn: return r.detection == DetectionOutcome::Unknown ? kNone : detectionOutcomeName(r.detection);
    case DetectedOnsetColumn: return onsetText(r.detectedOnset);
    case AnnotatedOnsetColumn: return onsetText(r.annotatedOnset);
    case ModeColumn: return !r.mode.isEmpty() ? m_taxonomy.displayName(r.mode)
                            // Only a mode the database still offers is suggested.
                            : isActive(r.suggestedMode) ? tr("%1 (suggested)").arg(m_taxonomy.displayName(r.suggestedMode))
                                                         : kNone;
    case ColumnCount: break;
    }
    return {};
}

QVariant QueueModel::sortValue(const QueueRow &r, int column) const
{
    switch (Column(column)) {
    case RankColumn: return r.rank > 0 ? QVariant(r.rank) : QVariant();
    case AuditColumn: return r.audit ? QVariant(1) : QVariant(); // audit rows first, the rest after
    case TrajectoryColumn: return r.key;
    case TaskColumn: return r.task;
    case PolicyColumn: return r.policy;
    case SuccessColumn: return r.success ? QVariant(int(*r.success)) : QVariant();
    case LengthColumn: return r.length;
    case UncertaintyColumn: return std::isnan(r.uncertainty) ? QVariant() : QVariant(r.uncertainty);
    case StatusColumn: return int(r.status);
    case AnnotatorColumn: return r.annotator;
    case DetectionColumn: return int(r.detection);
    case DetectedOnsetColumn: return onsetSort(r.detectedOnset);
    case AnnotatedOnsetColumn: return onsetSort(r.annotatedOnset);
    case ModeColumn: return r.mode.isEmpty() ? r.suggestedMode : r.mode;
    case ColumnCount: break;
    }
    return {};
}

QVariant QueueModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const QueueRow &r = m_rows[size_t(index.row())];
    const int column = index.column();
    switch (role) {
    case Qt::DisplayRole: return displayValue(r, column);
    case Qt::ToolTipRole:
        // Why the row is where it is, on the columns that show its place and its uncertainty.
        if ((column == RankColumn || column == UncertaintyColumn) && !r.rankingWhy.isEmpty())
            return r.rankingWhy;
        if (column == AuditColumn && r.audit)
            return auditExplanation();
        return r.task;
    case Qt::TextAlignmentRole:
        switch (column) {
        case RankColumn:
        case LengthColumn:
        case UncertaintyColumn:
        case DetectedOnsetColumn:
        case AnnotatedOnsetColumn: return int(Qt::AlignRight | Qt::AlignVCenter);
        default: return int(Qt::AlignLeft | Qt::AlignVCenter);
        }
    case Qt::DecorationRole: return column == StatusColumn ? statusColor(r.status) : QVariant();
    case SortRole: return sortValue(r, column);
    case IndexRole: return r.index;
    case KeyRole: return r.key;
    case StatusRole: return int(r.status);
    case AuditRole: return r.audit;
    case DetectionRole: return int(r.detection);
    case UncertaintyRole: return r.uncertainty;
    default: return {};
    }
}

QVariant QueueModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= ColumnCount)
        return QAbstractTableModel::headerData(section, orientation, role);
    if (role == Qt::TextAlignmentRole) {
        const bool right = section == RankColumn || section == LengthColumn || section == UncertaintyColumn ||
                           section == DetectedOnsetColumn || section == AnnotatedOnsetColumn;
        return int((right ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
    }
    if (role == Qt::ToolTipRole) {
        switch (Column(section)) {
        case RankColumn: return tr("Place in the queue under the selection strategy (hover a row for why)");
        case AuditColumn: return tr("Audit trajectories: drawn at random, never trained on, they measure the detector");
        case UncertaintyColumn: return tr("Detector uncertainty U_i (mean binary entropy of p_t) under the current model");
        case DetectedOnsetColumn: return tr("First alarm \u03c4_\u03b1 of the detector");
        case AnnotatedOnsetColumn: return tr("Annotated onset t_dev");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (Column(section)) {
    case RankColumn: return tr("Rank");
    case AuditColumn: return tr("Audit");
    case TrajectoryColumn: return tr("Trajectory");
    case TaskColumn: return tr("Task");
    case PolicyColumn: return tr("Policy");
    case SuccessColumn: return tr("Success");
    case LengthColumn: return tr("T");
    case UncertaintyColumn: return tr("U");
    case StatusColumn: return tr("Status");
    case AnnotatorColumn: return tr("Annotator");
    case DetectionColumn: return tr("Detection");
    case DetectedOnsetColumn: return tr("\u03c4 alarm");
    case AnnotatedOnsetColumn: return tr("t_dev");
    case ModeColumn: return tr("Mode");
    case ColumnCount: break;
    }
    return {};
}

} // namespace failurespot
