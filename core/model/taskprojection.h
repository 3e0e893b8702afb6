#pragma once

#include "data/trajectory.h"

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace failurespot {

// Removes from h_t what predicts the task, so a failure head trained on a few tasks reads less
// of which task it is on: iterative nullspace projection (INLP, Ravfogel et al. 2020), the
// representation of TaskProject-MLP (docs/method.md). Fitted on the training trajectories'
// early-window rows with their task ids: the rows are z-scored by their own statistics, a ridge
// classifier of the task is fitted, its directions are projected out, and again. Applying it
// needs nothing of a new task (unlike TaskNormalizer), so a monitor maps every episode the same
// way. One implementation for the experiment's candidate (core/experiment/transfertaskremoval)
// and the product (Detector::taskProjection), so both score alike. Value type; applyTo() is const.
class TaskProjection
{
public:
    struct Options
    {
        int iterations = 8;    // classifier rounds
        int maxDirections = 0; // at most this many directions removed; 0: max(1, F / 4)

        int directionLimit(int width) const { return maxDirections > 0 ? maxDirections : std::max(1, width / 4); }
    };

    TaskProjection() = default;
    // The state as a model file holds it: mean and scale (1 x F) and an orthonormal basis of
    // the removed directions (F x r, r <= F, in the z-scored space). Throws
    // std::invalid_argument naming the field ("mean", "scale", "directions") that is malformed.
    TaskProjection(Eigen::RowVectorXf mean, Eigen::RowVectorXf scale, Eigen::MatrixXf directions);

    // Fits on the early-window rows of the training trajectories stacked in `rows` (block b in
    // rows [blockOffsets[b], blockOffsets[b+1]), one block per trajectory, in the order the
    // z-scoring statistics are merged) with each block's task id. With fewer than two tasks
    // nothing is removed and only the z-scoring stays. Throws std::invalid_argument for
    // mismatched sizes, no rows or a non-finite value.
    static TaskProjection fit(const RowMatrixXf &rows, const std::vector<int> &blockOffsets, const std::vector<int> &blockTask,
                              const Options &options);

    int width() const { return int(m_mean.size()); }
    int removedDirections() const { return int(m_directions.cols()); }
    const Eigen::RowVectorXf &mean() const { return m_mean; }
    const Eigen::RowVectorXf &scale() const { return m_scale; }
    const Eigen::MatrixXf &directions() const { return m_directions; }

    // In place, rows (n x F) in any order: z-scored, then y <- y - (y Q) Q^T. Throws
    // std::invalid_argument for a wrong width.
    void applyTo(Eigen::Ref<RowMatrixXf> rows) const;

private:
    Eigen::RowVectorXf m_mean;
    Eigen::RowVectorXf m_scale;
    Eigen::MatrixXf m_directions; // F x r orthonormal
};

// The directions (F x r, orthonormal) that predict the task from `standardisedRows` (n x F),
// removed round by round: each round a ridge classifier of the one-hot task (rowTask, one per
// row) on the rows with the earlier rounds' directions projected out; at most `maxDirections`.
Eigen::MatrixXd taskPredictiveDirections(const Eigen::MatrixXd &standardisedRows, const std::vector<int> &rowTask,
                                         int maxDirections, int iterations = 8);

// The ridge regression's weights (features x targets), solved in the primal or the dual form,
// whichever system is smaller.
Eigen::MatrixXd ridgeWeights(const Eigen::MatrixXd &x, const Eigen::MatrixXd &y, double ridge);

} // namespace failurespot
