#pragma once

#include "eval/detectionoutcome.h"
#include "store/annotation.h"

#include <QCollator>
#include <QSortFilterProxyModel>

#include <optional>

namespace failurespot {

// Filters and sorts a QueueModel. Both modes list every trajectory (all are in the queue);
// Inspection mode may also filter by detection outcome and failure mode. Sorting uses the
// model's SortRole: numbers as numbers, text in natural case-insensitive order, and missing
// values (unranked, no U_i yet, no onset) after all others in either sort order.
class QueueFilterProxy : public QSortFilterProxyModel
{
    Q_OBJECT

public:
    enum class Mode { Queue, Inspection };

    explicit QueueFilterProxy(QObject *parent = nullptr);

    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    void setStatusFilter(std::optional<AnnotationStatus> status);
    std::optional<AnnotationStatus> statusFilter() const { return m_status; }
    void setTaskFilter(const QString &task); // empty = all tasks
    QString taskFilter() const { return m_task; }
    void setSearchText(const QString &text); // substring of key, task or annotator
    QString searchText() const { return m_search; }
    void setDetectionFilter(std::optional<DetectionOutcome> outcome); // Inspection mode only
    // Failure mode (the label's, else the suggestion); empty = all. Inspection mode only.
    void setModeFilter(const QString &mode);
    const QString &modeFilter() const { return m_modeFilter; }
    std::optional<DetectionOutcome> detectionFilter() const { return m_detection; }

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex &sourceParent) const override;
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;

private:
    Mode m_mode = Mode::Queue;
    std::optional<AnnotationStatus> m_status;
    QString m_task;
    QString m_search;
    std::optional<DetectionOutcome> m_detection;
    QString m_modeFilter;
    QCollator m_collator;
};

} // namespace failurespot
