#include "weaksupervision.h"

#include "data/dataerror.h"
#include "eval/auroc.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace failurespot {

double percentile(std::vector<float> values, double q)
{
    const size_t n = values.size();
    const double position = q / 100.0 * double(n - 1);
    const size_t lower = size_t(std::floor(position));
    const size_t upper = std::min(lower + 1, n - 1);
    std::nth_element(values.begin(), values.begin() + lower, values.end());
    const double a = values[lower];
    double b = a;
    if (upper != lower)
        b = *std::min_element(values.begin() + lower + 1, values.end());
    return a + (position - double(lower)) * (b - a);
}

ActionSignals signalsForTrajectory(const DatasetInfo &dataset, const TrajectoryInfo &info,
                                   const TrajectoryData &data)
{
    if (data.chunks.rows() > 0 && data.chunks.cols() > 0)
        return computeActionSignals(data.chunks, data.chunkSize, data.chunkSize == 1 ? 1 : dataset.execSteps,
                                    data.actionDim > 0 ? data.actionDim : int(data.chunks.cols() / data.chunkSize));
    const auto mse = data.signals.find(QStringLiteral("chunk_mse"));
    const auto norm = data.signals.find(QStringLiteral("action_norm"));
    if (mse == data.signals.end() || norm == data.signals.end())
        throw DataError(dataset.path, info.key, QStringLiteral("vla/action_chunks"),
                        QStringLiteral("weak supervision needs action chunks, or the chunk_mse and "
                                       "action_norm signals"));
    ActionSignals s;
    s.consistency = mse->second;
    s.magnitude = norm->second;
    s.execMagnitude = norm->second;
    return s;
}

WeakSupervision fitWeakSupervision(const std::vector<ActionSignals> &training,
                                   const std::vector<int> &failed,
                                   const WeakSupervisionOptions &options)
{
    WeakSupervision model;
    model.weights.beta = options.beta;
    model.separability = std::nan("");

    // Mean over each trajectory of the three bracketed terms of s_t: the mean of s is linear in
    // the etas, so the whole grid costs one pass over the data.
    std::vector<std::array<double, 3>> means;
    for (const ActionSignals &s : training) {
        auto term = [&](const Eigen::VectorXf &u) {
            return u.size() ? double((u + exponentialMovingAverage(u, options.beta)).mean()) : 0.0;
        };
        means.push_back({term(s.consistency), term(s.magnitude), term(s.execMagnitude)});
    }
    std::vector<int> labels;
    std::vector<size_t> known;
    for (size_t i = 0; i < failed.size() && i < training.size(); ++i) {
        if (failed[i] >= 0) {
            known.push_back(i);
            labels.push_back(failed[i]);
        }
    }
    const bool bothClasses = std::count(labels.begin(), labels.end(), 1) > 0 &&
                             std::count(labels.begin(), labels.end(), 0) > 0;
    const std::vector<float> grid = {-1.0f, -0.5f, -0.25f, 0.0f, 0.25f, 0.5f, 1.0f};
    const std::vector<float> eta1s = options.eta1 ? std::vector<float>{*options.eta1} : (bothClasses ? grid : std::vector<float>{0.0f});
    const std::vector<float> eta2s = options.eta2 ? std::vector<float>{*options.eta2} : (bothClasses ? grid : std::vector<float>{0.0f});
    double best = -1.0;
    for (float e1 : eta1s) {
        for (float e2 : eta2s) {
            double score = std::nan("");
            if (bothClasses) {
                std::vector<double> scores;
                for (size_t i : known)
                    scores.push_back(means[i][0] + e1 * means[i][1] + e2 * means[i][2]);
                score = auroc(scores, labels);
            }
            // Strictly better only, so ties keep the smaller weights met first around 0.
            const double rank = std::isnan(score) ? 0.0 : score;
            const bool smaller = std::abs(e1) + std::abs(e2) < std::abs(model.weights.eta1) + std::abs(model.weights.eta2);
            if (rank > best + 1e-12 || (std::abs(rank - best) <= 1e-12 && smaller)) {
                best = rank;
                model.weights.eta1 = e1;
                model.weights.eta2 = e2;
                model.separability = score;
            }
        }
    }
    if (options.eta1 && options.eta2)
        model.etaRule = QStringLiteral("set by the user");
    else if (bothClasses)
        model.etaRule = QStringLiteral("chosen on the training split: maximum trajectory AUROC of mean s over the grid {-1, -0.5, -0.25, 0, 0.25, 0.5, 1}");
    else
        model.etaRule = QStringLiteral("no trajectory outcomes in the training split: free etas set to 0 (consistency only)");

    std::vector<float> all;
    for (const ActionSignals &s : training) {
        const Eigen::VectorXf v = combineSignals(s, model.weights);
        all.insert(all.end(), v.data(), v.data() + v.size());
    }
    if (!all.empty()) {
        model.sLow = percentile(all, 1.0);
        model.sHigh = percentile(all, 99.0);
    }
    return model;
}

Eigen::VectorXf pseudoLabels(const ActionSignals &signals, const WeakSupervision &model)
{
    const Eigen::VectorXf s = combineSignals(signals, model.weights);
    const float scale = float(model.sHigh - model.sLow + 1e-8);
    return ((s.array() - float(model.sLow)) / scale).cwiseMax(0.0f).cwiseMin(1.0f).matrix();
}

} // namespace failurespot
