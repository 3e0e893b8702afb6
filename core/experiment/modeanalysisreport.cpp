#include "experiment/modeanalysis.h"
#include "data/notanumber.h"

#include <QJsonArray>
#include <QTextStream>

#include <cmath>

namespace failurespot {

namespace {

QString cell(double v, int decimals, double scale = 1.0)
{
    return std::isfinite(v) ? QString::number(v * scale, 'f', decimals) : QStringLiteral("--");
}

QString modeTitle(const ModeAnalysis &a, const QString &mode)
{
    if (const auto named = a.modeNames.find(mode); named != a.modeNames.end())
        return named->second;
    const QString title = failureModeTitle(mode);
    return title.isEmpty() ? mode : title;
}

QString sourcesText(const ModeCount &c)
{
    QStringList parts;
    for (const auto &[source, n] : c.bySource)
        parts << (c.bySource.size() == 1 ? modeSourceName(source) : QStringLiteral("%1 %2").arg(modeSourceName(source)).arg(n));
    return parts.join(QStringLiteral(", "));
}

} // namespace

QJsonObject toJson(const ModeAnalysis &a)
{
    QJsonArray counts;
    for (const ModeCount &c : a.counts) {
        QJsonObject sources;
        for (const auto &[source, n] : c.bySource)
            sources.insert(modeSourceName(source), n);
        counts.append(QJsonObject{{QStringLiteral("mode"), c.mode},
                                  {QStringLiteral("title"), modeTitle(a, c.mode)},
                                  {QStringLiteral("count"), c.count},
                                  {QStringLiteral("share"), jsonNumber(a.deviating > 0 ? double(c.count) / a.deviating : NAN)},
                                  {QStringLiteral("sources"), sources}});
    }
    QJsonArray clusters;
    for (int j = 0; j < a.clusterNames.size(); ++j)
        clusters.append(QJsonObject{{QStringLiteral("name"), a.clusterNames[j]},
                                    {QStringLiteral("description"), a.clusterDescriptions.value(j)}});
    const QJsonObject discovery{{QStringLiteral("k"), a.clusterCount},
                                {QStringLiteral("criterion"), a.criterion},
                                {QStringLiteral("silhouette"), jsonNumber(a.silhouette)},
                                {QStringLiteral("purity"), jsonNumber(a.purity)},
                                {QStringLiteral("adjusted_rand"), jsonNumber(a.adjustedRand)},
                                {QStringLiteral("clustered"), a.clustered},
                                {QStringLiteral("tagged"), a.tagged},
                                {QStringLiteral("clusters"), clusters}};
    QJsonArray representatives;
    for (const ModeRepresentative &r : a.representatives)
        representatives.append(QJsonObject{{QStringLiteral("mode"), r.mode},
                                           {QStringLiteral("trajectory"), r.trajectory},
                                           {QStringLiteral("key"), r.key},
                                           {QStringLiteral("onset"), r.onset},
                                           {QStringLiteral("onset_frame"), r.onsetFrame},
                                           {QStringLiteral("frames"), r.frameCount},
                                           {QStringLiteral("rule"), QStringLiteral("first by index among failures with frames and an onset")}});
    QJsonArray methods;
    for (const MethodModeResult &m : a.methods)
        methods.append(QJsonObject{{QStringLiteral("method"), m.method},
                                   {QStringLiteral("applicable"), m.applicable},
                                   {QStringLiteral("note"), m.note},
                                   {QStringLiteral("modes"), modeMetricsToJson(m.modes)}});
    return QJsonObject{{QStringLiteral("dataset"), a.dataset},
                       {QStringLiteral("policy"), a.policy},
                       {QStringLiteral("path"), a.path},
                       {QStringLiteral("trajectories"), a.trajectories},
                       {QStringLiteral("deviating"), a.deviating},
                       {QStringLiteral("alpha"), a.alpha},
                       {QStringLiteral("counts"), counts},
                       {QStringLiteral("discovery"), discovery},
                       {QStringLiteral("representatives"), representatives},
                       {QStringLiteral("methods"), methods},
                       {QStringLiteral("notes"), QJsonArray::fromStringList(a.notes)}};
}

QJsonObject modeAnalysesToJson(const std::vector<ModeAnalysis> &analyses)
{
    QJsonArray datasets;
    for (const ModeAnalysis &a : analyses)
        datasets.append(toJson(a));
    return QJsonObject{{QStringLiteral("datasets"), datasets},
                       {QStringLiteral("quantile"), QStringLiteral("linear")},
                       {QStringLiteral("calibration"), QStringLiteral("seen-task evaluation successes")},
                       {QStringLiteral("evaluated"), QStringLiteral("seen- and unseen-task evaluation trajectories")}};
}

QString renderModeMarkdown(const std::vector<ModeAnalysis> &analyses)
{
    QString text;
    QTextStream s(&text);
    for (const ModeAnalysis &a : analyses) {
        s << "## " << a.dataset << " (policy " << a.policy << ")\n\n"
          << a.trajectories << " trajectories, " << a.deviating << " deviating (failures and recovered deviations).\n\n"
          << "| Mode | Count | Share | Source |\n|---|---:|---:|---|\n";
        for (const ModeCount &c : a.counts)
            s << "| " << modeTitle(a, c.mode) << " (" << c.mode << ") | " << c.count << " | "
              << cell(a.deviating > 0 ? double(c.count) / a.deviating : NAN, 1, 100.0) << " % | " << sourcesText(c) << " |\n";
        s << "\nDiscovery over " << a.clustered << " deviating trajectories (" << a.tagged << " with a known mode): "
          << (a.criterion.isEmpty() ? QStringLiteral("k = %1").arg(a.clusterCount) : a.criterion) << "; silhouette "
          << cell(a.silhouette, 3) << "; purity " << cell(a.purity, 3) << ", ARI " << cell(a.adjustedRand, 3)
          << " against the known modes.\n";
        for (int j = 0; j < a.clusterNames.size(); ++j)
            s << "- cluster " << j << " \"" << a.clusterNames[j] << "\": " << a.clusterDescriptions.value(j) << "\n";
        s << "\nRepresentatives (first failure by index with frames and an onset): ";
        QStringList reps;
        for (const ModeRepresentative &r : a.representatives)
            reps << QStringLiteral("%1 %2 (t_dev %3)").arg(r.mode, r.key).arg(r.onset);
        s << reps.join(QStringLiteral("; ")) << ".\n";
        for (const QString &n : a.notes)
            s << "\nNote: " << n << ".\n";
        for (const MethodModeResult &m : a.methods) {
            s << "\n### " << a.dataset << ": " << m.method << "\n\n";
            if (!m.applicable) {
                // runMethod's notes sometimes already start with "not applicable".
                const bool says = m.note.startsWith(QLatin1String("not applicable"), Qt::CaseInsensitive);
                s << (says ? QString() : QStringLiteral("Not applicable: ")) << m.note << ".\n";
                continue;
            }
            s << "Band alpha = " << a.alpha << ", evaluation trajectories (seen and unseen tasks).\n\n"
              << "| Mode | Count | Detection rate | Median delay (timestamps) | Median delay (normalised) | TS AUROC |\n"
              << "|---|---:|---:|---:|---:|---:|\n";
            for (const ModeMetrics &r : m.modes)
                s << "| " << r.mode << " | " << r.count << " | " << cell(r.detectionRate, 1, 100.0) << " % | "
                  << cell(r.medianDelay, 1) << " | " << cell(r.medianDelayNormalised, 3) << " | "
                  << cell(r.timestampAuroc, 1, 100.0) << " |\n";
        }
        s << "\n";
    }
    return text;
}

} // namespace failurespot
