#include "permodemetrics.h"
#include "data/notanumber.h"

#include "eval/auroc.h"

#include <QJsonObject>

#include <cmath>
#include <limits>
#include <map>

namespace failurespot {

namespace {


bool isSuccess(const QString &mode)
{
    return mode.isEmpty() || mode == QLatin1String("none");
}

double median(std::vector<double> values)
{
    return values.empty() ? kNaN : linearQuantile(std::move(values), 0.5);
}

void appendTimestamps(const EvaluatedTrajectory &t, std::vector<double> &scores, std::vector<int> &labels)
{
    const Eigen::Index n = std::min(t.scores.size(), t.labels.size());
    for (Eigen::Index k = 0; k < n; ++k) {
        scores.push_back(double(t.scores[k]));
        labels.push_back(t.labels[k] > 0.5f ? 1 : 0);
    }
}

} // namespace

std::vector<ModeMetrics> perModeMetrics(const std::vector<EvaluatedTrajectory> &trajectories,
                                        const std::vector<QString> &modes, const ConformalBand &band)
{
    const size_t n = std::min(trajectories.size(), modes.size());
    std::map<QString, std::vector<size_t>> byMode;
    std::vector<size_t> successes;
    for (size_t i = 0; i < n; ++i) {
        if (isSuccess(modes[i]))
            successes.push_back(i);
        else
            byMode[modes[i]].push_back(i);
    }
    std::vector<double> successScores;
    std::vector<int> successLabels;
    for (const size_t i : successes)
        appendTimestamps(trajectories[i], successScores, successLabels);

    std::vector<ModeMetrics> out;
    for (const auto &[mode, members] : byMode) {
        ModeMetrics m;
        m.mode = mode;
        m.count = int(members.size());
        std::vector<double> delays, normalised;
        std::vector<double> scores = successScores;
        std::vector<int> labels = successLabels;
        for (const size_t i : members) {
            const EvaluatedTrajectory &t = trajectories[i];
            appendTimestamps(t, scores, labels);
            const int tau = band.firstAlarm(t.scores);
            if (tau < 0)
                continue;
            ++m.detected;
            if (t.tDev >= 0 && t.scores.size() > 0) {
                delays.push_back(double(tau - t.tDev));
                normalised.push_back(double(tau - t.tDev) / double(t.scores.size()));
            }
        }
        m.detectionRate = double(m.detected) / double(m.count);
        m.medianDelay = median(std::move(delays));
        m.medianDelayNormalised = median(std::move(normalised));
        m.timestampAuroc = auroc(scores, labels);
        out.push_back(m);
    }
    return out;
}

QJsonArray modeMetricsToJson(const std::vector<ModeMetrics> &metrics)
{
    QJsonArray out;
    for (const ModeMetrics &m : metrics) {
        out.append(QJsonObject{
            {QStringLiteral("mode"), m.mode},
            {QStringLiteral("count"), m.count},
            {QStringLiteral("detected"), m.detected},
            {QStringLiteral("detection_rate"), jsonNumber(m.detectionRate)},
            {QStringLiteral("median_delay"), jsonNumber(m.medianDelay)},
            {QStringLiteral("median_delay_normalised"), jsonNumber(m.medianDelayNormalised)},
            {QStringLiteral("timestamp_auroc"), jsonNumber(m.timestampAuroc)},
        });
    }
    return out;
}

} // namespace failurespot
