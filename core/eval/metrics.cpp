#include "metrics.h"

#include "auroc.h"

#include <QJsonArray>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace failurespot {

std::map<int, int> taskMinimumSteps(const std::vector<std::pair<int, int>> &taskAndLength)
{
    std::map<int, int> out;
    for (const auto &[task, length] : taskAndLength) {
        auto it = out.find(task);
        if (it == out.end() || length < it->second)
            out[task] = length;
    }
    return out;
}

AlphaMetrics alarmMetrics(const std::vector<EvaluatedTrajectory> &trajectories, const ConformalBand &band)
{
    AlphaMetrics m;
    m.alpha = band.alpha;
    double tp = 0, p = 0, tn = 0, n = 0, ttp = 0, tpos = 0, ttn = 0, tneg = 0, detected = 0, annotated = 0;
    int failed = 0;
    for (const EvaluatedTrajectory &t : trajectories) {
        bool flagged = false;
        int first = -1;
        for (Eigen::Index k = 0; k < t.scores.size(); ++k) {
            const bool alarm = double(t.scores[k]) >= band.at(int(k));
            if (alarm && first < 0)
                first = int(k);
            flagged = flagged || alarm;
            if (t.labels[k] > 0.5f) {
                ++p;
                tp += alarm;
            } else {
                ++n;
                tn += !alarm;
            }
        }
        if (t.failed) {
            ++tpos;
            ttp += flagged;
            const double T = double(t.scores.size());
            detected += first < 0 ? 1.0 : first / T;
            annotated += t.tDev < 0 ? 1.0 : t.tDev / T;
            ++failed;
        } else {
            ++tneg;
            ttn += !flagged;
        }
    }
    m.tprTimestep = p ? tp / p : std::nan("");
    m.tnrTimestep = n ? tn / n : std::nan("");
    m.balancedAccuracy = (m.tprTimestep + m.tnrTimestep) / 2.0;
    m.tprTrajectory = tpos ? ttp / tpos : std::nan("");
    m.tnrTrajectory = tneg ? ttn / tneg : std::nan("");
    m.meanDetectedOnset = failed ? detected / failed : std::nan("");
    m.meanAnnotatedOnset = failed ? annotated / failed : std::nan("");
    return m;
}

DetectionMetrics evaluateDetection(const std::vector<EvaluatedTrajectory> &trajectories,
                                   const std::map<int, int> &taskMinSteps, const std::vector<ConformalBand> &bands)
{
    std::vector<double> s, sEarly, trajectoryMax, trajectoryMaxFull;
    std::vector<int> y, yEarly, trajectoryLabel;
    for (const EvaluatedTrajectory &t : trajectories) {
        if (t.scores.size() != t.labels.size())
            throw std::invalid_argument("trajectory " + t.key.toStdString() + ": scores and labels differ in length");
        const auto it = taskMinSteps.find(t.task);
        const int limit = it == taskMinSteps.end() ? int(t.scores.size()) : it->second;
        double early = -std::numeric_limits<double>::infinity(), full = early;
        for (Eigen::Index k = 0; k < t.scores.size(); ++k) {
            s.push_back(t.scores[k]);
            y.push_back(t.labels[k] > 0.5f);
            full = std::max(full, double(t.scores[k]));
            if (k < limit) {
                sEarly.push_back(t.scores[k]);
                yEarly.push_back(t.labels[k] > 0.5f);
                early = std::max(early, double(t.scores[k]));
            }
        }
        trajectoryMax.push_back(early);
        trajectoryMaxFull.push_back(full);
        trajectoryLabel.push_back(t.failed);
    }
    // One class only (a split without a failure, or without a success) leaves an AUROC
    // undefined: NaN, never a number such as 0.5 that would pass for chance in a mean.
    DetectionMetrics m;
    m.timestampAuroc = auroc(s, y);
    m.timestampAurocEarly = auroc(sEarly, yEarly);
    m.trajectoryAuroc = auroc(trajectoryMax, trajectoryLabel);
    m.trajectoryAurocFull = auroc(trajectoryMaxFull, trajectoryLabel);
    for (const ConformalBand &b : bands)
        m.perAlpha.push_back(alarmMetrics(trajectories, b));
    return m;
}

QJsonObject metricsToJson(const DetectionMetrics &m)
{
    auto number = [](double v) { return std::isnan(v) ? QJsonValue() : QJsonValue(v); };
    QJsonArray alphas;
    for (const AlphaMetrics &a : m.perAlpha)
        alphas.append(QJsonObject{{QStringLiteral("alpha"), a.alpha},
                                  {QStringLiteral("tpr_timestep"), number(a.tprTimestep)},
                                  {QStringLiteral("tnr_timestep"), number(a.tnrTimestep)},
                                  {QStringLiteral("balanced_accuracy"), number(a.balancedAccuracy)},
                                  {QStringLiteral("tpr_trajectory"), number(a.tprTrajectory)},
                                  {QStringLiteral("tnr_trajectory"), number(a.tnrTrajectory)},
                                  {QStringLiteral("mean_detected_onset"), number(a.meanDetectedOnset)},
                                  {QStringLiteral("mean_annotated_onset"), number(a.meanAnnotatedOnset)}});
    return QJsonObject{{QStringLiteral("timestamp_auroc"), number(m.timestampAuroc)},
                       {QStringLiteral("timestamp_auroc_before_task_min_step"), number(m.timestampAurocEarly)},
                       {QStringLiteral("trajectory_auroc"), number(m.trajectoryAuroc)},
                       {QStringLiteral("trajectory_auroc_full_length"), number(m.trajectoryAurocFull)},
                       {QStringLiteral("alphas"), alphas}};
}

} // namespace failurespot
