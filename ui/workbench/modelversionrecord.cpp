#include "modelversionrecord.h"

#include "data/notanumber.h"

#include <cmath>

namespace failurespot {

QJsonObject versionMetrics(const RoundModel &m, double alpha)
{
    const AuditEstimates &e = m.estimates;
    QJsonObject metrics{{QStringLiteral("phase"), trainingPhaseId(m.phase)},
                        {QStringLiteral("start"), trainingPhaseId(m.start)},
                        {QStringLiteral("labels"), m.labels},
                        {QStringLiteral("audit_labels"), m.auditLabels},
                        {QStringLiteral("annotator_seconds"), m.trainingSeconds},
                        {QStringLiteral("audit_seconds"), m.auditSeconds},
                        // Audit estimates: null until there are enough audit labels for them.
                        {QStringLiteral("timestamp_auroc"), jsonNumber(e.timestampAuroc.value)},
                        {QStringLiteral("timestamp_auroc_low"), jsonNumber(e.timestampAuroc.low)},
                        {QStringLiteral("timestamp_auroc_high"), jsonNumber(e.timestampAuroc.high)},
                        {QStringLiteral("trajectory_auroc"), jsonNumber(e.trajectoryAuroc)},
                        {QStringLiteral("evaluated"), e.labeled},
                        {QStringLiteral("evaluation_source"), QStringLiteral("audit labels")},
                        {QStringLiteral("alarm_precision"), jsonNumber(e.alarms.precision.value)},
                        {QStringLiteral("alarm_recall"), jsonNumber(e.alarms.recall.value)},
                        {QStringLiteral("band"), m.bandNote},
                        {QStringLiteral("alpha"), m.band ? m.band->alpha : alpha}};
    if (m.truth.trajectories > 0)
        metrics.insert(QStringLiteral("truth_timestamp_auroc"), jsonNumber(m.truth.timestampAuroc));
    if (m.autoArm)
        metrics.insert(QStringLiteral("auto_arm"), strategyName(*m.autoArm));
    if (m.autoReward)
        metrics.insert(QStringLiteral("auto_reward"), *m.autoReward);
    return metrics;
}

std::vector<RecordedVersion> recordedVersions(const std::vector<ModelVersion> &versions)
{
    std::vector<RecordedVersion> out;
    for (const ModelVersion &v : versions) {
        RecordedVersion w;
        w.id = v.id;
        w.detectorFile = v.filePath;
        w.labels = v.metrics.value(QStringLiteral("labels")).toInt();
        // Versions recorded before annotator time was kept have no place on the minutes axis.
        const QJsonValue seconds = v.metrics.value(QStringLiteral("annotator_seconds"));
        w.trainingSeconds = seconds.isDouble() ? seconds.toDouble() : std::nan("");
        w.auditSeconds = v.metrics.value(QStringLiteral("audit_seconds")).toDouble(0.0);
        if (const auto arm = parseStrategy(v.metrics.value(QStringLiteral("auto_arm")).toString()); arm && *arm != SelectionStrategy::Auto)
            w.autoArm = arm;
        if (const QJsonValue reward = v.metrics.value(QStringLiteral("auto_reward")); reward.isDouble())
            w.autoReward = reward.toDouble();
        out.push_back(w);
    }
    return out;
}

} // namespace failurespot
