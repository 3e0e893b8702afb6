#include "queueranking.h"

#include "active/rankingexplanation.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

QueueRanking rankQueue(const ExperimentData &d, const WorkbenchSplit &split, const WorkbenchLabels &labels,
                       const std::vector<Eigen::VectorXf> &probabilities, SelectionStrategy strategy, unsigned seed,
                       double budgetFraction)
{
    const size_t n = probabilities.size();
    QueueRanking q;
    q.strategy = strategy;
    q.rank.assign(n, 0);
    q.score.assign(n, std::nan(""));
    q.explanation.assign(n, QString());
    std::vector<Candidate> open;
    std::vector<int> done;
    SelectionContext context;
    context.seed = seed;
    for (int i : split.pool) {
        const Eigen::VectorXf embedding = d.features.trajectory(i).colwise().mean().transpose();
        if (labels.human.count(i)) {
            done.push_back(i);
            context.labeledEmbeddings.push_back(embedding);
        } else {
            open.push_back({i, probabilities[size_t(i)], embedding});
        }
    }
    // Mixed: the campaign is the round budget's share of the pool, as the learning curves' 40 %.
    const int campaign = std::max(1, selectionBudget(std::max(budgetFraction, 0.4), int(split.pool.size())));
    context.progress = std::min(1.0, double(done.size()) / campaign);
    for (const RankedTrajectory &r : selectTrajectories(open, int(open.size()), strategy, context)) {
        q.order.push_back(r.index);
        q.score[size_t(r.index)] = r.score;
        q.explanation[size_t(r.index)] = rankingExplanation(r, strategy);
    }
    // Labeled ones last, by entropy, so a relabel still finds them in a stable place.
    std::vector<double> entropy(n, 0.0);
    for (int i : done)
        entropy[size_t(i)] = trajectoryUncertainty(probabilities[size_t(i)], SelectionStrategy::Entropy);
    std::stable_sort(done.begin(), done.end(), [&](int a, int b) { return entropy[size_t(a)] > entropy[size_t(b)]; });
    for (int i : done) {
        q.order.push_back(i);
        q.explanation[size_t(i)] = QStringLiteral("labeled: ranked after every unlabeled trajectory");
    }
    for (size_t k = 0; k < q.order.size(); ++k)
        q.rank[size_t(q.order[k])] = int(k) + 1;
    return q;
}

} // namespace failurespot
