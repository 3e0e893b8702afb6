#pragma once

#include "queuerow.h"

#include "store/failuretaxonomy.h"

#include <QAbstractTableModel>
#include <QHash>

#include <vector>

namespace failurespot {

// The labeling queue and the inspection table: one row per trajectory. Display roles are for
// people; SortRole returns raw values (a null QVariant for "no value": unranked, NaN, no onset)
// so QueueFilterProxy can sort numbers as numbers and keep missing values last.
class QueueModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column {
        RankColumn,
        AuditColumn,
        TrajectoryColumn,
        TaskColumn,
        PolicyColumn,
        SuccessColumn,
        LengthColumn,
        UncertaintyColumn,
        StatusColumn,
        AnnotatorColumn,
        DetectionColumn,
        DetectedOnsetColumn,
        AnnotatedOnsetColumn,
        ModeColumn,
        ColumnCount
    };
    enum Role { SortRole = Qt::UserRole + 1, IndexRole, KeyRole, StatusRole, AuditRole, DetectionRole, UncertaintyRole };

    explicit QueueModel(QObject *parent = nullptr);

    // Same dataset indices in the same order (a re-rank, new U_i, new statuses): dataChanged for
    // the rows that differ, so views keep their current index and selection. Otherwise a reset.
    void setRows(std::vector<QueueRow> rows);
    // The names the mode column shows (the label database's taxonomy).
    void setTaxonomy(const FailureTaxonomy &taxonomy);
    // Matched by QueueRow::index; ignored when the trajectory is not in the model.
    void updateRow(const QueueRow &row);
    int rowOfIndex(int datasetIndex) const; // -1 when absent
    const QueueRow &row(int row) const;
    const std::vector<QueueRow> &rows() const { return m_rows; }
    QStringList tasks() const; // distinct, sorted

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    static bool sameRow(const QueueRow &a, const QueueRow &b);

private:
    QVariant displayValue(const QueueRow &r, int column) const;
    QVariant sortValue(const QueueRow &r, int column) const;
    void rebuildLookup();
    bool isActive(const QString &mode) const;

    std::vector<QueueRow> m_rows;
    FailureTaxonomy m_taxonomy = FailureTaxonomy::builtIn();
    QHash<int, int> m_rowOfIndex; // dataset index -> row
};

} // namespace failurespot
