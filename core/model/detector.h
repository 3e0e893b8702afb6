#pragma once

#include "detectorconfig.h"
#include "loss.h"

#include "data/trajectory.h"
#include "signals/weaksupervision.h"

#include <Eigen/Core>
#include <QString>

namespace failurespot {

// Per-feature z-scoring with training statistics (identity when disabled).
struct FeatureScaler
{
    Eigen::RowVectorXf mean;
    Eigen::RowVectorXf inverseStd;

    bool enabled() const { return mean.size() > 0; }
    void applyTo(Eigen::Ref<RowMatrixXf> rows) const;
};

// A trained failure detector: architecture, weights, and everything needed to score new data
// the way it was trained (feature statistics, the pseudo-label normalisation). Value type;
// scoring is const and may run on several threads at once.
struct Detector
{
    DetectorConfig config;
    FeatureScaler scaler;
    Eigen::VectorXf parameters;
    WeakSupervision weak;          // the pseudo-label percentiles of the pretraining data
    LabelSource trainedOn = LabelSource::Weak;
    QString parent;                // model this one was fine-tuned from (file name), if any
    QString notes;

    bool isValid() const { return parameters.size() > 0; }

    // p_t = sigmoid(logit_t) for every row of one trajectory's features (T x F, raw, in time
    // order): what uncertainty-based selection reads.
    Eigen::VectorXf probabilities(const Eigen::Ref<const RowMatrixXf> &features) const;

    // The failure score the band calibrates and alarms compare, per row: p_t, except for a
    // detector trained with the cumulative loss (SAFE-MLP), whose loss trains
    // s_t = sum_{tau<=t} p_tau, so s_t is its score (as in SAFE's code).
    Eigen::VectorXf score(const Eigen::Ref<const RowMatrixXf> &features) const;
    // The same score from probabilities() already computed, for callers that want both
    // without running the network twice.
    Eigen::VectorXf scoreFromProbabilities(Eigen::VectorXf p) const;
    bool scoresCumulatively() const { return trainedOn == LabelSource::Cumulative; }
    // What score() returns, for charts and reports: "p_t" or "s_t = Σ p_τ".
    QString scoreName() const;

    // Versioned binary file with a checksum, written atomically. Throws DataError.
    void save(const QString &path) const;
    static Detector load(const QString &path);
};

} // namespace failurespot
