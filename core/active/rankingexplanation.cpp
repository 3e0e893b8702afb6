#include "rankingexplanation.h"

namespace failurespot {

QString rankingExplanation(const RankedTrajectory &r, SelectionStrategy strategy)
{
    const QString u = QString::number(r.uncertainty, 'f', 3);
    switch (strategy) {
    case SelectionStrategy::Random:
        return QStringLiteral("random: drawn by a seeded shuffle (U = %1, not used)").arg(u);
    case SelectionStrategy::Diverse:
        return QStringLiteral("diverse: score %1 = U %2 (mean binary entropy) - penalty for cosine similarity %3 to those ranked above")
            .arg(QString::number(r.score, 'f', 3), u, QString::number(r.similarity, 'f', 2));
    case SelectionStrategy::Stratified:
        return QStringLiteral("stratified: cluster %1, which had %2 labels when this one was ranked; most uncertain left in it, U = %3")
            .arg(r.cluster + 1).arg(r.clusterLabels).arg(u);
    case SelectionStrategy::Mixed:
        return r.explored ? QStringLiteral("mixed: drawn at random for exploration (U = %1)").arg(u)
                          : QStringLiteral("mixed: exploitation, U = %1 (mean binary entropy)").arg(u);
    case SelectionStrategy::EntropyPerSecond:
        return QStringLiteral("entropy-per-second: score %1 = U %2 (mean binary entropy) / %3 predicted seconds to label")
            .arg(QString::number(r.score, 'g', 3), u, QString::number(r.cost, 'f', 0));
    default:
        return QStringLiteral("%1: U = %2 (%3)").arg(strategyName(strategy), u, strategyDescription(strategy));
    }
}

} // namespace failurespot
