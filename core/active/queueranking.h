#pragma once

#include "active/selection.h"
#include "active/workbenchlabels.h"
#include "active/workbenchsplit.h"

#include <QString>

#include <vector>

namespace failurespot {

// The queue's order: the pool's unlabeled trajectories by the strategy (from p_t), then the
// labeled ones by entropy. Per dataset index: rank (1-based, 0 outside the pool), the
// strategy's score and the sentence that explains it.
struct QueueRanking
{
    SelectionStrategy strategy = SelectionStrategy::Entropy;
    std::vector<int> order;            // pool trajectories, first = ask first
    std::vector<int> rank;             // per dataset index
    std::vector<double> score;         // per dataset index, NaN outside the pool
    std::vector<QString> explanation;  // per dataset index
};
QueueRanking rankQueue(const ExperimentData &d, const WorkbenchSplit &split, const WorkbenchLabels &labels,
                       const std::vector<Eigen::VectorXf> &probabilities, SelectionStrategy strategy, unsigned seed,
                       double budgetFraction);

} // namespace failurespot
