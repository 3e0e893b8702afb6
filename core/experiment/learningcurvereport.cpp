#include "learningcurvereport.h"

#include "experiment/experimentsplit.h"
#include "experiment/learningcurve.h"
#include "experiment/learningcurvesummary.h"

#include <QJsonArray>

#include <cmath>

namespace failurespot {

namespace {

QJsonObject metricSummary(const QJsonObject &summary, const QString &strategy, const QString &metric)
{
    return summary.value(strategy).toObject().value(metric).toObject();
}

double areaMean(const QJsonObject &summary, const QString &strategy, const QString &metric)
{
    const QJsonValue v = metricSummary(summary, strategy, metric).value(QStringLiteral("area")).toObject().value(QStringLiteral("mean"));
    return v.isDouble() ? v.toDouble() : std::nan("");
}

QString percent(const QJsonValue &v, int decimals = 1)
{
    return v.isDouble() ? QString::number(100.0 * v.toDouble(), 'f', decimals) : QStringLiteral("n/a");
}

QString areaCell(const QJsonObject &m)
{
    const QJsonObject area = m.value(QStringLiteral("area")).toObject();
    return QStringLiteral("%1 ± %2").arg(percent(area.value(QStringLiteral("mean"))), percent(area.value(QStringLiteral("ci95"))));
}

QString differenceCell(const QJsonObject &m, const QString &key = QStringLiteral("vs_random"))
{
    const QJsonObject d = m.value(key).toObject();
    if (d.isEmpty())
        return QStringLiteral("n/a");
    const QString sign = d.value(QStringLiteral("mean")).toDouble() >= 0 ? QStringLiteral("+") : QString();
    QString cell = QStringLiteral("%1%2 [%3, %4]; %5/%6")
                       .arg(sign, percent(d.value(QStringLiteral("mean"))), percent(d.value(QStringLiteral("low"))),
                            percent(d.value(QStringLiteral("high"))))
                       .arg(d.value(QStringLiteral("wins")).toInt())
                       .arg(d.value(QStringLiteral("losses")).toInt());
    if (d.value(QStringLiteral("holm_p")).isDouble())
        cell += QStringLiteral(", Holm p = %1").arg(d.value(QStringLiteral("holm_p")).toDouble(), 0, 'g', 2);
    return cell;
}

QString reachCell(const QJsonObject &m, const QString &key, int decimals)
{
    const QJsonObject l = m.value(key).toObject();
    double sum = 0.0;
    const QJsonArray values = l.value(QStringLiteral("values")).toArray();
    for (const QJsonValue &v : values)
        sum += v.toDouble();
    const QJsonValue ratio = l.value(QStringLiteral("ratio_to_random"));
    QString cell = QStringLiteral("%1 (%2)").arg(values.isEmpty() ? 0.0 : sum / values.size(), 0, 'f', decimals)
                       .arg(ratio.isDouble() ? QString::number(ratio.toDouble(), 'f', 2) : QStringLiteral("n/a"));
    if (const int missed = l.value(QStringLiteral("not_reached")).toInt())
        cell += QStringLiteral(", %1 not reached").arg(missed);
    return cell;
}

QString coverageLine(const QJsonObject &coverage)
{
    const int points = coverage.value(QStringLiteral("points")).toInt();
    if (points == 0)
        return QStringLiteral("Audit estimate: no round had an audit interval (too few audit labels or no failure among them).\n\n");
    return QStringLiteral("Audit estimate of the seen timestamp AUROC (95 % bootstrap interval from the audit labels alone) "
                          "covers the held-out seen value in %1 % of %2 (strategy, seed, round) points (mean width %3 "
                          "points) and in %4 % of the %5 last rounds.\n\n")
        .arg(percent(coverage.value(QStringLiteral("coverage")), 0))
        .arg(points)
        .arg(percent(coverage.value(QStringLiteral("mean_width")), 1))
        .arg(percent(coverage.value(QStringLiteral("last_round_coverage")), 0))
        .arg(coverage.value(QStringLiteral("last_round_points")).toInt());
}

} // namespace

QJsonObject learningCurveWinners(const std::map<QString, std::vector<QJsonObject>> &summaries, const std::map<QString, QStringList> &datasets)
{
    const QString metric = learningCurveSummaryMetrics().first();
    QJsonObject winners;
    for (const auto &[start, perDataset] : summaries) {
        QStringList strategies;
        for (const QJsonObject &s : perDataset)
            for (const QString &k : s.keys())
                if (k != kOracleStrategy && !strategies.contains(k))
                    strategies << k;
        QString best;
        int bestWins = -1;
        double bestArea = -1.0;
        QJsonObject detail;
        for (const QString &strategy : strategies) {
            int wins = 0;
            double areaSum = 0.0;
            QJsonArray beats, worse;
            for (size_t d = 0; d < perDataset.size(); ++d) {
                const double mine = areaMean(perDataset[d], strategy, metric);
                bool top = std::isfinite(mine);
                for (const QString &other : strategies)
                    if (other != strategy && areaMean(perDataset[d], other, metric) > mine)
                        top = false;
                wins += top;
                areaSum += std::isfinite(mine) ? mine : 0.0;
                const QJsonObject vs = metricSummary(perDataset[d], strategy, metric).value(QStringLiteral("vs_random")).toObject();
                if (strategy != QLatin1String("random") && vs.value(QStringLiteral("low")).toDouble() > 0)
                    beats.append(datasets.at(start)[qsizetype(d)]);
                if (strategy != QLatin1String("random") && vs.value(QStringLiteral("high")).toDouble() < 0)
                    worse.append(datasets.at(start)[qsizetype(d)]);
            }
            detail.insert(strategy, QJsonObject{{QStringLiteral("highest_area_on"), wins}, {QStringLiteral("beats_random_on"), beats},
                                                {QStringLiteral("worse_than_random_on"), worse}});
            const double area = areaSum / double(std::max<size_t>(1, perDataset.size()));
            if (worse.isEmpty() && (wins > bestWins || (wins == bestWins && area > bestArea))) {
                best = strategy;
                bestWins = wins;
                bestArea = area;
            }
        }
        winners.insert(start, QJsonObject{{QStringLiteral("strategy"), best}, {QStringLiteral("metric"), metric},
                                          {QStringLiteral("datasets"), int(perDataset.size())}, {QStringLiteral("strategies"), detail}});
    }
    return winners;
}

QString learningCurveMarkdown(const QJsonObject &results)
{
    const QJsonObject cost = results.value(QStringLiteral("cost")).toObject();
    QString md = QStringLiteral("# Learning curves\n\n%1 seeds; rounds of %2 % of the seen-task training trajectories up to %3 %; "
                                "%4; %5 % of the labels so far are audit draws (random, never trained on). Labels cost "
                                "%6 s + %7 s per timestep of the trajectory (cost model: %8). Areas are the mean level of "
                                "the curve (normalised area), AUROC in percent, ± the 95 % t-interval over seeds: over "
                                "the labels axis, and over annotator-minutes up to the minutes every strategy's curve "
                                "reaches in the same seed. \"vs random\": paired difference of the area, bootstrap 95 % "
                                "interval, wins/losses over seeds, and the paired t-test's p Holm-adjusted over every "
                                "comparison with random of the table (both axes, every metric). \"labels to 95 %\": mean "
                                "labels until the curve reaches 95 % of random's full-budget value in the same seed, and "
                                "the ratio to random's; \"minutes to random's final\": mean minutes until it reaches random's "
                                "full-budget value, and the ratio to random's own.\n")
                     .arg(results.value(QStringLiteral("seeds")).toInt())
                     .arg(100.0 * results.value(QStringLiteral("round_fraction")).toDouble())
                     .arg(100.0 * results.value(QStringLiteral("max_fraction")).toDouble())
                     .arg(results.value(QStringLiteral("warm_start")).toBool() ? QStringLiteral("each round continues from the previous model")
                                                                               : QStringLiteral("each round fine-tunes the start model"))
                     .arg(100.0 * results.value(QStringLiteral("audit_share")).toDouble(0.0))
                     .arg(cost.value(QStringLiteral("fixed_seconds")).toDouble())
                     .arg(cost.value(QStringLiteral("seconds_per_timestep")).toDouble())
                     .arg(cost.value(QStringLiteral("source")).toString());
    if (results.value(QStringLiteral("reveal")).toString() == QLatin1String("outcomes"))
        md += QStringLiteral("\nThe rounds reveal **trajectory outcomes** (every step labeled with the outcome), not timestamps: "
                             "the \"TS AUROC\" columns are per-step AUROCs against the outcome, and the seen trajectory AUROC "
                             "(max score before the task's shortest rollout) is the one to read.\n");
    if (results.contains(QStringLiteral("default_strategy")))
        md += QStringLiteral("\nThe queue's default order: **%1**.\n").arg(results.value(QStringLiteral("default_strategy")).toString());
    const QStringList &metrics = learningCurveSummaryMetrics();
    const QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
    for (const QJsonValue &nameValue : results.value(QStringLiteral("dataset_order")).toArray()) {
        const QString name = nameValue.toString();
        const QJsonObject entry = datasets.value(name).toObject();
        const bool singleTask = entry.value(QStringLiteral("single_task")).toBool();
        const QJsonObject starts = entry.value(QStringLiteral("starts")).toObject();
        for (auto s = starts.begin(); s != starts.end(); ++s) {
            md += QStringLiteral("\n## %1, start: %2\n\n").arg(name, s.key());
            const QString labels = entry.value(QStringLiteral("labels")).toString();
            if (!labels.isEmpty() && labels != QLatin1String("ground truth"))
                md += QStringLiteral("Labels revealed from %1.\n\n").arg(labels);
            if (entry.contains(QStringLiteral("note")))
                md += entry.value(QStringLiteral("note")).toString() + QStringLiteral("\n\n");
            if (singleTask)
                md += QStringLiteral("One task: the pool and the held-out set are rollouts of the same task; unseen is not applicable.\n\n");
            md += coverageLine(s.value().toObject().value(QStringLiteral("audit_coverage")).toObject());
            md += QStringLiteral("| strategy | area, seen TS AUROC | vs random | area over minutes | vs random | labels to 95 % (ratio) "
                                 "| minutes to random's final (ratio) | area, unseen TS AUROC | vs random | area, seen trajectory AUROC |\n"
                                 "|---|---|---|---|---|---|---|---|---|---|\n");
            const QJsonObject summary = s.value().toObject().value(QStringLiteral("summary")).toObject();
            const QString na = QString::fromLatin1(kNotApplicableUnseen);
            for (auto st = summary.begin(); st != summary.end(); ++st) {
                const QJsonObject byMetric = st.value().toObject();
                const QJsonObject seen = byMetric.value(metrics[0]).toObject(), unseen = byMetric.value(metrics[1]).toObject();
                const QJsonObject minutesArea{{QStringLiteral("area"), seen.value(QStringLiteral("area_minutes"))}};
                md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 |\n")
                          .arg(st.key(), areaCell(seen), differenceCell(seen), areaCell(minutesArea),
                               differenceCell(seen, QStringLiteral("vs_random_minutes")), reachCell(seen, QStringLiteral("labels_to_95"), 1),
                               reachCell(seen, QStringLiteral("minutes_to_random_final"), 1), singleTask ? na : areaCell(unseen),
                               singleTask ? na : differenceCell(unseen))
                          .arg(areaCell(byMetric.value(metrics[2]).toObject()));
            }
            for (auto st = summary.begin(); st != summary.end(); ++st) {
                const QJsonObject arms = st.value().toObject().value(QStringLiteral("arms")).toObject();
                if (arms.isEmpty())
                    continue;
                QStringList parts;
                for (auto a = arms.begin(); a != arms.end(); ++a)
                    parts << QStringLiteral("%1 %2 % (mean reward %3)")
                                 .arg(a.key(), percent(a.value().toObject().value(QStringLiteral("share")), 0),
                                      a.value().toObject().value(QStringLiteral("mean_reward")).isDouble()
                                          ? QString::number(a.value().toObject().value(QStringLiteral("mean_reward")).toDouble(), 'f', 3)
                                          : QStringLiteral("n/a"));
                md += QStringLiteral("\n%1's rounds by arm: %2.\n").arg(st.key(), parts.join(QStringLiteral(", ")));
            }
        }
    }
    const QJsonObject winners = results.value(QStringLiteral("winner")).toObject();
    md += QStringLiteral("\n## Winner (highest area of the seen timestamp AUROC on the most datasets, never worse than random beyond the interval)\n\n");
    for (auto w = winners.begin(); w != winners.end(); ++w)
        md += QStringLiteral("- start %1: **%2** over %3 datasets\n")
                  .arg(w.key(), w.value().toObject().value(QStringLiteral("strategy")).toString())
                  .arg(w.value().toObject().value(QStringLiteral("datasets")).toInt());
    return md;
}

} // namespace failurespot
