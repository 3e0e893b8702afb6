#pragma once

#include "active/annotationcost.h"
#include "active/selection.h"
#include "active/auditset.h"
#include "active/knownlabels.h"

#include <QString>

#include <vector>

namespace failurespot {

// How the queue is ordered this round.
struct QueueRankingOptions
{
    SelectionStrategy strategy = defaultStrategy();
    SelectionStrategy autoArm = SelectionStrategy::Entropy; // with strategy Auto: the round's arm
    unsigned seed = 0;
    double budgetFraction = 0.15;                  // the round's budget, a share of the dataset
    AnnotationCostModel cost = defaultCostModel(); // entropy-per-second's predicted seconds
};

// The queue's order over every trajectory. The unlabeled ones come in blocks of a round's
// budget: in each block auditPlaces(share, budget) places, spread evenly, go to the unlabeled
// audit trajectories in their draw order, the others to the strategy's ranking of the
// unlabeled non-audit ones (when either runs out, the other fills). The labeled ones follow, by
// entropy. Per dataset index: rank (1-based), the strategy's score (NaN for audit and labeled
// rows) and the sentence that explains it.
struct QueueRanking
{
    SelectionStrategy strategy = SelectionStrategy::Entropy;
    SelectionStrategy arm = SelectionStrategy::Entropy; // what ranked: the strategy, or auto's arm
    int budget = 0;                    // a round's places
    int auditPlaces = 0;               // of them for audit trajectories
    std::vector<int> order;            // every trajectory, first = ask first
    std::vector<int> rank;             // per dataset index
    std::vector<double> score;         // per dataset index
    std::vector<QString> explanation;  // per dataset index
};
QueueRanking rankQueue(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                       const std::vector<Eigen::VectorXf> &probabilities, const QueueRankingOptions &options);

// The tooltip of an audit row: why it is asked and what its label does.
QString auditExplanation();

} // namespace failurespot
