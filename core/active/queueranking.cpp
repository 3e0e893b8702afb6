#include "queueranking.h"

#include "active/rankingexplanation.h"
#include "model/datasetarrays.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

QString auditExplanation()
{
    return QStringLiteral("audit: drawn at random, never trained on, measures the detector");
}

QueueRanking rankQueue(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                       const std::vector<Eigen::VectorXf> &probabilities, const QueueRankingOptions &options)
{
    const size_t n = probabilities.size();
    QueueRanking q;
    q.strategy = options.strategy;
    q.arm = options.strategy == SelectionStrategy::Auto ? options.autoArm : options.strategy;
    if (q.arm == SelectionStrategy::Auto)
        q.arm = SelectionStrategy::Entropy;
    q.rank.assign(n, 0);
    q.score.assign(n, std::nan(""));
    q.explanation.assign(n, QString());
    q.budget = std::max(1, selectionBudget(options.budgetFraction, int(n)));
    q.auditPlaces = auditPlaces(audit.share, q.budget);

    std::vector<Candidate> open;
    std::vector<int> done, openAudit;
    SelectionContext context;
    context.seed = options.seed;
    context.autoArm = q.arm;
    for (int i : audit.others) {
        const Eigen::VectorXf embedding = d.features.trajectory(i).colwise().mean().transpose();
        if (labels.human.count(i)) {
            done.push_back(i);
            context.labeledEmbeddings.push_back(embedding);
        } else {
            Candidate c{i, probabilities[size_t(i)], embedding};
            c.cost = options.cost.seconds(d.rows(i)); // before labeling, the annotator watches all of it
            open.push_back(std::move(c));
        }
    }
    for (int i : audit.members)
        (labels.human.count(i) ? done : openAudit).push_back(i);

    // Mixed: the campaign is the round budget's share of the non-audit trajectories, as the
    // learning curves' 40 %.
    const int campaign = std::max(1, selectionBudget(std::max(options.budgetFraction, 0.4), int(audit.others.size())));
    context.progress = std::min(1.0, double(context.labeledEmbeddings.size()) / campaign);
    const std::vector<RankedTrajectory> ranked = selectTrajectories(open, int(open.size()), q.arm, context);
    const QString prefix = options.strategy == SelectionStrategy::Auto
                               ? QStringLiteral("auto (this round: %1): ").arg(strategyName(q.arm))
                               : QString();
    for (const RankedTrajectory &r : ranked) {
        q.score[size_t(r.index)] = r.score;
        q.explanation[size_t(r.index)] = prefix + rankingExplanation(r, q.arm);
    }
    for (int i : openAudit)
        q.explanation[size_t(i)] = auditExplanation();

    // Within each block of `budget` places, place j is an audit one when (j * a) mod budget < a:
    // exactly a of them, spread evenly, the first place of the block among them.
    size_t nextRanked = 0, nextAudit = 0;
    for (size_t place = 0; nextRanked < ranked.size() || nextAudit < openAudit.size(); ++place) {
        const size_t j = place % size_t(q.budget);
        const bool auditPlace = (j * size_t(q.auditPlaces)) % size_t(q.budget) < size_t(q.auditPlaces);
        if ((auditPlace && nextAudit < openAudit.size()) || nextRanked == ranked.size())
            q.order.push_back(openAudit[nextAudit++]);
        else
            q.order.push_back(ranked[nextRanked++].index);
    }
    // Labeled ones last, by entropy, so a relabel still finds them in a stable place.
    std::vector<double> entropy(n, 0.0);
    for (int i : done)
        entropy[size_t(i)] = trajectoryUncertainty(probabilities[size_t(i)], SelectionStrategy::Entropy);
    std::stable_sort(done.begin(), done.end(), [&](int a, int b) { return entropy[size_t(a)] > entropy[size_t(b)]; });
    for (int i : done) {
        q.order.push_back(i);
        q.explanation[size_t(i)] = audit.contains(i) ? QStringLiteral("labeled, %1").arg(auditExplanation())
                                                     : QStringLiteral("labeled: ranked after every unlabeled trajectory");
    }
    for (size_t k = 0; k < q.order.size(); ++k)
        q.rank[size_t(q.order[k])] = int(k) + 1;
    return q;
}

} // namespace failurespot
