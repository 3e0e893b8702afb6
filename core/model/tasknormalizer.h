#pragma once

#include "data/trajectory.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>

#include <map>

namespace failurespot {

// How a task's rows are mapped before a detector sees them, from that task's own statistics.
enum class TaskNormalization {
    Centre,      // x - mean_task
    Standardise, // (x - mean_task) / std_task, per feature
    Whiten,      // (x - mean_task) W_task, W the ZCA whitening of the shrunk task covariance
};
QString taskNormalizationName(TaskNormalization mode); // "centre", "standardise", "whiten"
// Throws std::invalid_argument for any other name.
TaskNormalization taskNormalizationFromName(const QString &name);

// Running statistics of one task's rows (Welford / Chan's pairwise merge, in double).
struct TaskStatistics
{
    long long count = 0;
    Eigen::VectorXd mean;      // F
    Eigen::VectorXd m2;        // F: sum of squared deviations from the mean
    Eigen::MatrixXd comoment;  // F x F: sum of outer products of the deviations (Whiten only)
};

// Per-task normalisation that needs no labels: at deployment a new task's first rollouts exist
// before any of them is labelled, so its hidden states can be standardised, whitened or
// centred by their own statistics. observe() adds unlabeled rows of a task (any number of
// calls, any order: the result is that of all rows at once), finalize() turns the statistics
// into transforms, apply() maps a row by its task's transform; a task never observed, or with
// fewer than minRows rows, is mapped by the pooled statistics of every observed row (the
// fallback a monitor uses before a new task's first rollout ends). (Projecting out the
// directions that predict the task is TaskProjection's, taskprojection.h.) Serialises to JSON
// with its statistics, so a loaded normaliser keeps updating. Value type; apply() is const and
// thread-safe.
class TaskNormalizer
{
public:
    struct Options
    {
        TaskNormalization mode = TaskNormalization::Standardise;
        long long minRows = 2;   // below this a task uses the pooled statistics
        double shrinkage = 0.1;  // Whiten: covariance (1 - s) C + s diag(C)
        double varianceFloor = 1e-12; // std floored at sqrt(1e-12): constant features stay finite
    };

    TaskNormalizer() = default;
    TaskNormalizer(int width, const Options &options);

    int width() const { return m_width; }
    const Options &options() const { return m_options; }

    // Adds rows (n x width) to the task's statistics and to the pooled ones. Throws
    // std::invalid_argument for a wrong width or a non-finite value.
    void observe(const QString &task, const Eigen::Ref<const RowMatrixXf> &rows);
    // Recomputes the transforms from the statistics; needed after observe() before apply().
    void finalize();
    bool isFinalized() const { return m_finalized; }

    bool hasTask(const QString &task) const; // observed with at least minRows rows
    long long rowCount(const QString &task) const;
    const std::map<QString, TaskStatistics> &tasks() const { return m_tasks; }
    const TaskStatistics &pooled() const { return m_pooled; }

    // The row (1 x width) mapped by its task's transform. Throws std::logic_error when not
    // finalized or nothing was observed, std::invalid_argument for a wrong width.
    Eigen::RowVectorXf apply(const QString &task, const Eigen::Ref<const Eigen::RowVectorXf> &row) const;
    // In place, every row of one task.
    void applyTo(const QString &task, Eigen::Ref<RowMatrixXf> rows) const;

    QJsonObject toJson() const;
    // Throws std::invalid_argument naming the field that is missing or malformed.
    static TaskNormalizer fromJson(const QJsonObject &json);

private:
    struct Transform
    {
        Eigen::RowVectorXf mean;
        Eigen::RowVectorXf scale;  // Centre/Standardise: per-feature factor
        Eigen::MatrixXf whitening; // Whiten: width x width
    };
    Transform makeTransform(const TaskStatistics &s) const;
    const Transform &transformFor(const QString &task) const;

    int m_width = 0;
    Options m_options;
    std::map<QString, TaskStatistics> m_tasks;
    TaskStatistics m_pooled;
    std::map<QString, Transform> m_transforms;
    Transform m_pooledTransform;
    bool m_finalized = false;
};

} // namespace failurespot
