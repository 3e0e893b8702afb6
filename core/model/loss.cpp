#include "loss.h"

#include <cmath>

namespace failurespot {

QString labelSourceName(LabelSource source)
{
    switch (source) {
    case LabelSource::Weak: return QStringLiteral("weak");
    case LabelSource::Timestamp: return QStringLiteral("timestamp");
    case LabelSource::Trajectory: return QStringLiteral("trajectory");
    case LabelSource::Cumulative: return QStringLiteral("cumulative");
    }
    return {};
}

bool parseLabelSource(const QString &name, LabelSource &source)
{
    for (LabelSource s : {LabelSource::Weak, LabelSource::Timestamp, LabelSource::Trajectory, LabelSource::Cumulative}) {
        if (labelSourceName(s) == name) {
            source = s;
            return true;
        }
    }
    return false;
}

double batchLoss(LabelSource source, const Eigen::Ref<const Eigen::VectorXf> &logits,
                 const Eigen::Ref<const Eigen::VectorXf> &targets,
                 const Eigen::Ref<const Eigen::VectorXf> &weights, const std::vector<int> &offsets,
                 const std::vector<int> &segmentFailed, Eigen::VectorXf &dLogits)
{
    const Eigen::Index n = logits.size();
    dLogits.resize(n);
    double loss = 0.0;
    if (source != LabelSource::Cumulative) {
        for (Eigen::Index r = 0; r < n; ++r) {
            const double z = logits[r], y = targets[r];
            // max(z, 0) - z y + log(1 + exp(-|z|)) is BCE-with-logits without overflow.
            loss += weights[r] * (std::max(z, 0.0) - z * y + std::log1p(std::exp(-std::abs(z))));
            const double p = 1.0 / (1.0 + std::exp(-z));
            dLogits[r] = float(weights[r] * (p - y));
        }
        return loss;
    }
    for (size_t j = 0; j + 1 < offsets.size(); ++j) {
        const double sign = segmentFailed[j] ? -1.0 : 1.0;
        double cumulative = 0.0;
        for (int r = offsets[j]; r < offsets[j + 1]; ++r) {
            cumulative += 1.0 / (1.0 + std::exp(-double(logits[r])));
            loss += sign * weights[r] * cumulative;
        }
        // d loss / d p_tau = sign * sum_{t >= tau} weight_t, accumulated backwards.
        double tail = 0.0;
        for (int r = offsets[j + 1] - 1; r >= offsets[j]; --r) {
            tail += weights[r];
            const double p = 1.0 / (1.0 + std::exp(-double(logits[r])));
            dLogits[r] = float(sign * tail * p * (1.0 - p));
        }
    }
    return loss;
}

} // namespace failurespot
