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

    // p_t for every row of one trajectory's features (T x F, raw, in time order).
    Eigen::VectorXf score(const Eigen::Ref<const RowMatrixXf> &features) const;

    // Versioned binary file with a checksum, written atomically. Throws DataError.
    void save(const QString &path) const;
    static Detector load(const QString &path);
};

} // namespace failurespot
