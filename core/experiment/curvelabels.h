#pragma once

#include "model/datasetarrays.h"

#include <QString>

#include <vector>

namespace failurespot {

// Where a learning curve's revealed labels come from: the file's ground truth, or the finished
// human labels of a label database (the newest per trajectory), which replace the ground truth
// where both exist.
struct CurveLabels
{
    std::vector<char> known; // per trajectory: has per-step labels to reveal and evaluate on
    int fromDatabase = 0;    // trajectories labeled from the database
    QString source;          // "ground truth", "<db>: N labels" or both, for the outputs
    QString digest;          // changes whenever any label does, so stale cells are recomputed
};

// Without `database`, the ground truth (a trajectory without it is unknown). With it, every
// labeled annotation of the dataset is applied to `data` (outcome, t_dev, per-step labels).
// Throws DataError naming the file when the database does not exist or cannot be read, and
// when no trajectory ends up with labels.
CurveLabels applyCurveLabels(const RolloutDataset &dataset, DatasetArrays &data, const QString &database);

// Trajectory outcomes as the revealed labels (`--reveal outcomes`, for data without timestamps
// such as the real pi0.5 RoboCasa rollouts): every step of a trajectory is labeled with its
// recorded outcome, so fine-tuning on them trains the trajectory-label detector on the labeled
// trajectories only; trajectories without an outcome are unknown. `hasTimestampLabels` is left
// false, so the evaluation's timestamp numbers are per-step AUROCs against the outcome and the
// trajectory AUROC is the one that means what it says. Throws DataError when no trajectory has an
// outcome.
CurveLabels outcomeCurveLabels(const RolloutDataset &dataset, DatasetArrays &data);

} // namespace failurespot
