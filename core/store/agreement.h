#pragma once

#include "labelexport.h"

#include <QJsonObject>

#include <optional>

namespace failurespot {

// Inter-annotator agreement of one trajectory. Only annotations with status "labeled" and an
// outcome count. Pairs are unordered annotator pairs; the onset difference is taken over the
// pairs where both annotators gave a t_dev.
struct TrajectoryAgreement
{
    QString dataset;
    QString trajectory;
    int length = 0;
    QStringList annotators;                 // labeled annotators, sorted
    int onsetPairs = 0;                     // pairs with both t_dev
    std::optional<double> meanTDevDiff;     // timestamps
    std::optional<double> medianTDevDiff;
    std::optional<double> kappa;            // nullopt when chance agreement is 1 (one class only)
    double observedAgreement = 0.0;         // fraction of (pair, timestep) items that agree
};

struct AgreementReport
{
    std::vector<TrajectoryAgreement> trajectories; // those with two or more labeled annotations
    int onsetPairs = 0;
    std::optional<double> meanTDevDiff;
    std::optional<double> medianTDevDiff;
    std::optional<double> kappa;
    double observedAgreement = 0.0;
    long long items = 0;                    // (pair, timestep) items pooled into kappa
};

// Per-timestep labels come from timestepLabels(T, outcome == failure, t_dev, t_rec). Cohen's
// kappa is pooled: every (annotator pair, timestep) item of every trajectory enters one 2x2
// table, the pair's annotators in name order as rater A and B; with two annotators this is
// exactly Cohen's kappa over all their timesteps.
AgreementReport computeAgreement(const LabelSet &labels);

QJsonObject agreementToJson(const AgreementReport &report);

} // namespace failurespot
