#include "learningcurvesummary.h"

#include "experiment/jsonfiles.h"
#include "experiment/learningcurve.h"
#include "experiment/learningcurvereport.h"
#include "experiment/pairedstatistics.h"

#include "eval/studentt.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace failurespot {

namespace {

double pointValue(const QJsonObject &point, const QString &key)
{
    const QStringList parts = key.split(u'.');
    const QJsonValue v = point.value(parts[0]).toObject().value(parts[1]);
    return v.isDouble() ? v.toDouble() : std::nan("");
}

QJsonArray array(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(jsonNumber(x));
    return a;
}

double meanOf(const std::vector<double> &v)
{
    double sum = 0.0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            sum += x;
            ++n;
        }
    return n ? sum / n : std::nan("");
}

// One strategy's seeds: labels, annotator-minutes and per-metric values per round, and the
// audit estimates of the seen timestamp AUROC.
struct SeedCurve
{
    std::vector<double> labels, minutes;
    std::map<QString, std::vector<double>> values;
    std::vector<double> estimate, low, high; // NaN where a round had no audit interval
    std::vector<QString> arms;               // per round after the start: the strategy that picked
    std::vector<double> rewards;             // auto: the bandit's reward per round (NaN otherwise)
};

double numberOr(const QJsonValue &v, double otherwise = std::nan(""))
{
    return v.isDouble() ? v.toDouble() : otherwise;
}

std::map<int, SeedCurve> seedCurves(const QJsonObject &bySeed)
{
    std::map<int, SeedCurve> curves;
    for (auto it = bySeed.begin(); it != bySeed.end(); ++it) {
        SeedCurve c;
        for (const QJsonValue &value : it.value().toObject().value(QStringLiteral("points")).toArray()) {
            const QJsonObject p = value.toObject();
            c.labels.push_back(p.value(QStringLiteral("labels")).toDouble());
            c.minutes.push_back(numberOr(p.value(QStringLiteral("minutes"))));
            for (const QString &m : learningCurveSummaryMetrics())
                c.values[m].push_back(pointValue(p, m));
            if (p.contains(QStringLiteral("arm"))) {
                c.arms.push_back(p.value(QStringLiteral("arm")).toString());
                c.rewards.push_back(numberOr(p.value(QStringLiteral("reward"))));
            }
            const QJsonObject e = p.value(QStringLiteral("audit_estimate")).toObject();
            c.estimate.push_back(numberOr(e.value(QStringLiteral("timestamp_auroc"))));
            c.low.push_back(numberOr(e.value(QStringLiteral("low"))));
            c.high.push_back(numberOr(e.value(QStringLiteral("high"))));
        }
        curves[it.key().toInt()] = std::move(c);
    }
    return curves;
}

// The mean level of (x, y) over [x_0, limit], the last segment cut at `limit` by linear
// interpolation: curves that spend different minutes are compared on the range they all cover.
double areaUpTo(const std::vector<double> &x, const std::vector<double> &y, double limit)
{
    if (x.size() < 2 || x.size() != y.size() || !(limit > x.front()))
        return std::nan("");
    double area = 0.0;
    for (size_t k = 1; k < x.size() && x[k - 1] < limit; ++k) {
        if (!std::isfinite(y[k]) || !std::isfinite(y[k - 1]) || !std::isfinite(x[k]))
            return std::nan("");
        const double right = std::min(x[k], limit);
        const double yRight = x[k] > x[k - 1] ? y[k - 1] + (y[k] - y[k - 1]) * (right - x[k - 1]) / (x[k] - x[k - 1]) : y[k];
        area += 0.5 * (y[k - 1] + yRight) * (right - x[k - 1]);
    }
    return area / (limit - x.front());
}

// x at which the curve first reaches `target` (the point's own x, as labelsToReach), or the
// last x with `notReached` counted.
double reachOrLast(const std::vector<double> &x, const std::vector<double> &y, double target, int &notReached)
{
    for (size_t k = 0; k < std::min(x.size(), y.size()); ++k)
        if (std::isfinite(y[k]) && y[k] >= target)
            return x[k];
    ++notReached;
    return x.empty() ? std::nan("") : x.back();
}

QJsonObject seriesJson(const std::vector<double> &values)
{
    return {{QStringLiteral("values"), array(values)}, {QStringLiteral("mean"), jsonNumber(meanOf(values))},
            {QStringLiteral("ci95"), jsonNumber(confidenceHalfWidth(values))}};
}

QJsonObject reachJson(const std::vector<double> &mine, const std::vector<double> &random, int notReached)
{
    double sum = 0.0, randomSum = 0.0;
    for (size_t k = 0; k < std::min(mine.size(), random.size()); ++k) {
        sum += mine[k];
        randomSum += random[k];
    }
    return {{QStringLiteral("values"), array(mine)}, {QStringLiteral("not_reached"), notReached},
            {QStringLiteral("ratio_to_random"), jsonNumber(!random.empty() && randomSum > 0 ? sum / randomSum : std::nan(""))}};
}

QJsonObject differenceJson(const std::vector<double> &mine, const std::vector<double> &random)
{
    const PairedDifference d = pairedDifference(mine, random);
    std::vector<double> differences;
    for (size_t k = 0; k < std::min(mine.size(), random.size()); ++k)
        differences.push_back(mine[k] - random[k]);
    return {{QStringLiteral("pairs"), d.pairs}, {QStringLiteral("wins"), d.wins}, {QStringLiteral("losses"), d.losses},
            {QStringLiteral("ties"), d.ties}, {QStringLiteral("mean"), jsonNumber(d.mean)}, {QStringLiteral("low"), jsonNumber(d.low)},
            {QStringLiteral("high"), jsonNumber(d.high)}, {QStringLiteral("sign_test_p"), jsonNumber(d.pValue)},
            {QStringLiteral("t_test_p"), jsonNumber(d.pairs >= 2 ? pairedTTestPValue(differences) : std::nan(""))}};
}

// The comparisons with random shown in one start's table, Holm-adjusted together: each
// strategy's area difference on both axes for every summary metric.
void adjustFamily(QJsonObject &summary)
{
    struct Ref
    {
        QString strategy, metric, key;
    };
    std::vector<Ref> refs;
    std::vector<double> p;
    for (auto st = summary.begin(); st != summary.end(); ++st) {
        const QJsonObject byMetric = st.value().toObject();
        for (auto m = byMetric.begin(); m != byMetric.end(); ++m)
            for (const QString &key : {QStringLiteral("vs_random"), QStringLiteral("vs_random_minutes")}) {
                const QJsonObject d = m.value().toObject().value(key).toObject();
                if (st.key() == QLatin1String("random") || st.key() == kOracleStrategy || d.isEmpty())
                    continue;
                refs.push_back({st.key(), m.key(), key});
                p.push_back(numberOr(d.value(QStringLiteral("t_test_p"))));
            }
    }
    const std::vector<double> adjusted = holmAdjust(p);
    for (size_t k = 0; k < refs.size(); ++k) {
        QJsonObject byMetric = summary.value(refs[k].strategy).toObject();
        QJsonObject one = byMetric.value(refs[k].metric).toObject();
        QJsonObject d = one.value(refs[k].key).toObject();
        d.insert(QStringLiteral("holm_p"), jsonNumber(adjusted[k]));
        d.insert(QStringLiteral("family"), int(refs.size()));
        one.insert(refs[k].key, d);
        byMetric.insert(refs[k].metric, one);
        summary.insert(refs[k].strategy, byMetric);
    }
}

// How often the audit estimate's interval covers the held-out seen timestamp AUROC, over every
// (strategy, seed, round) with an interval and at the last round only.
QJsonObject auditCoverage(const std::map<QString, std::map<int, SeedCurve>> &all)
{
    int covered = 0, defined = 0, lastCovered = 0, lastDefined = 0;
    double width = 0.0;
    const QString metric = learningCurveSummaryMetrics().first();
    for (const auto &[strategy, seeds] : all)
        for (const auto &[seed, c] : seeds) {
            const std::vector<double> &truth = c.values.at(metric);
            for (size_t k = 0; k < truth.size(); ++k) {
                if (!std::isfinite(c.low[k]) || !std::isfinite(c.high[k]) || !std::isfinite(truth[k]))
                    continue;
                const bool in = truth[k] >= c.low[k] && truth[k] <= c.high[k];
                covered += in;
                ++defined;
                width += c.high[k] - c.low[k];
                if (k + 1 == truth.size()) {
                    lastCovered += in;
                    ++lastDefined;
                }
            }
        }
    return {{QStringLiteral("points"), defined},
            {QStringLiteral("coverage"), jsonNumber(defined ? double(covered) / defined : std::nan(""))},
            {QStringLiteral("mean_width"), jsonNumber(defined ? width / defined : std::nan(""))},
            {QStringLiteral("last_round_points"), lastDefined},
            {QStringLiteral("last_round_coverage"), jsonNumber(lastDefined ? double(lastCovered) / lastDefined : std::nan(""))}};
}

// Which strategies picked a strategy's rounds (auto: the bandit's draws) and their mean reward.
QJsonObject armShares(const std::map<int, SeedCurve> &seeds)
{
    std::map<QString, std::pair<int, std::vector<double>>> byArm;
    int rounds = 0;
    for (const auto &[seed, c] : seeds)
        for (size_t k = 0; k < c.arms.size(); ++k) {
            auto &[count, rewards] = byArm[c.arms[k]];
            ++count;
            ++rounds;
            if (std::isfinite(c.rewards[k]))
                rewards.push_back(c.rewards[k]);
        }
    QJsonObject out;
    for (const auto &[arm, entry] : byArm)
        out.insert(arm, QJsonObject{{QStringLiteral("rounds"), entry.first},
                                    {QStringLiteral("share"), double(entry.first) / std::max(1, rounds)},
                                    {QStringLiteral("mean_reward"), jsonNumber(meanOf(entry.second))}});
    return out;
}

QJsonObject summariseStart(QJsonObject start)
{
    const QJsonObject curves = start.value(QStringLiteral("curves")).toObject();
    std::map<QString, std::map<int, SeedCurve>> all;
    for (auto it = curves.begin(); it != curves.end(); ++it)
        all[it.key()] = seedCurves(it.value().toObject());
    const auto random = all.find(QStringLiteral("random"));
    // Per seed, the minutes every strategy's curve covers (the smallest final spend).
    std::map<int, double> commonMinutes;
    for (const auto &[strategy, seeds] : all)
        for (const auto &[seed, c] : seeds) {
            const double last = c.minutes.empty() ? std::nan("") : c.minutes.back();
            auto [it, added] = commonMinutes.try_emplace(seed, last);
            if (!added)
                it->second = std::min(it->second, last);
        }
    QJsonObject mean, ci, summary;
    for (const auto &[strategy, seeds] : all) {
        // The rounds every seed's curve has; a strategy without any seed's curve has none (not
        // SIZE_MAX rounds: fuzz_experiment_manifest ran the loop below out of memory that way).
        size_t rounds = seeds.empty() ? 0 : SIZE_MAX;
        for (const auto &[seed, c] : seeds)
            rounds = std::min(rounds, c.labels.size());
        QJsonObject m, h, s;
        std::vector<double> labelsMean, minutesMean;
        for (size_t r = 0; r < rounds; ++r) {
            std::vector<double> at, minutes;
            for (const auto &[seed, c] : seeds) {
                at.push_back(c.labels[r]);
                minutes.push_back(c.minutes[r]);
            }
            labelsMean.push_back(meanOf(at));
            minutesMean.push_back(meanOf(minutes));
        }
        m.insert(QStringLiteral("labels"), array(labelsMean));
        m.insert(QStringLiteral("minutes"), array(minutesMean));
        for (const QString &metric : learningCurveSummaryMetrics()) {
            std::vector<double> perRoundMean, perRoundCi, area, areaMinutes, toTarget, minutesToTarget, minutesToFinal;
            std::vector<double> randomArea, randomAreaMinutes, randomToTarget, randomMinutesToTarget, randomMinutesToFinal;
            for (size_t r = 0; r < rounds; ++r) {
                std::vector<double> at;
                for (const auto &[seed, c] : seeds)
                    at.push_back(c.values.at(metric)[r]);
                perRoundMean.push_back(meanOf(at));
                perRoundCi.push_back(confidenceHalfWidth(at));
            }
            int notReached = 0, minutesNotReached = 0, finalNotReached = 0, ignored = 0;
            for (const auto &[seed, c] : seeds) {
                const std::vector<double> &v = c.values.at(metric);
                area.push_back(normalisedArea(c.labels, v));
                areaMinutes.push_back(areaUpTo(c.minutes, v, commonMinutes[seed]));
                const SeedCurve *reference = nullptr;
                if (random != all.end() && random->second.count(seed))
                    reference = &random->second.at(seed);
                const std::vector<double> &rv = reference ? reference->values.at(metric) : v;
                const double target = 0.95 * rv.back();
                toTarget.push_back(reachOrLast(c.labels, v, target, notReached));
                minutesToTarget.push_back(reachOrLast(c.minutes, v, target, minutesNotReached));
                minutesToFinal.push_back(reachOrLast(c.minutes, v, rv.back(), finalNotReached));
                if (reference) {
                    randomArea.push_back(normalisedArea(reference->labels, rv));
                    randomAreaMinutes.push_back(areaUpTo(reference->minutes, rv, commonMinutes[seed]));
                    randomToTarget.push_back(reachOrLast(reference->labels, rv, target, ignored));
                    randomMinutesToTarget.push_back(reachOrLast(reference->minutes, rv, target, ignored));
                    randomMinutesToFinal.push_back(reachOrLast(reference->minutes, rv, rv.back(), ignored));
                }
            }
            QJsonObject one{{QStringLiteral("area"), seriesJson(area)},
                            {QStringLiteral("area_minutes"), seriesJson(areaMinutes)},
                            {QStringLiteral("labels_to_95"), reachJson(toTarget, randomToTarget, notReached)},
                            {QStringLiteral("minutes_to_95"), reachJson(minutesToTarget, randomMinutesToTarget, minutesNotReached)},
                            {QStringLiteral("minutes_to_random_final"), reachJson(minutesToFinal, randomMinutesToFinal, finalNotReached)}};
            if (!randomArea.empty()) {
                one.insert(QStringLiteral("vs_random"), differenceJson(area, randomArea));
                one.insert(QStringLiteral("vs_random_minutes"), differenceJson(areaMinutes, randomAreaMinutes));
            }
            s.insert(metric, one);
            m.insert(metric, array(perRoundMean));
            h.insert(metric, array(perRoundCi));
        }
        const QJsonObject arms = armShares(seeds);
        if (arms.size() > 1)
            s.insert(QStringLiteral("arms"), arms);
        mean.insert(strategy, m);
        ci.insert(strategy, h);
        summary.insert(strategy, s);
    }
    adjustFamily(summary);
    start.insert(QStringLiteral("mean"), mean);
    start.insert(QStringLiteral("ci95"), ci);
    start.insert(QStringLiteral("summary"), summary);
    start.insert(QStringLiteral("audit_coverage"), auditCoverage(all));
    return start;
}

} // namespace

const QStringList &learningCurveSummaryMetrics()
{
    static const QStringList m = {QStringLiteral("seen.timestamp_auroc"), QStringLiteral("unseen.timestamp_auroc"),
                                  QStringLiteral("seen.trajectory_auroc")};
    return m;
}

double normalisedArea(const std::vector<double> &labels, const std::vector<double> &values)
{
    if (labels.size() < 2 || labels.size() != values.size() || !(labels.back() > labels.front()))
        return std::nan("");
    double area = 0.0;
    for (size_t k = 1; k < labels.size(); ++k) {
        if (!std::isfinite(values[k]) || !std::isfinite(values[k - 1]))
            return std::nan("");
        area += 0.5 * (values[k] + values[k - 1]) * (labels[k] - labels[k - 1]);
    }
    return area / (labels.back() - labels.front());
}

double labelsToReach(const std::vector<double> &labels, const std::vector<double> &values, double target)
{
    for (size_t k = 0; k < std::min(labels.size(), values.size()); ++k)
        if (std::isfinite(values[k]) && values[k] >= target)
            return labels[k];
    return -1.0;
}

double signTestPValue(int wins, int losses)
{
    const int n = wins + losses;
    if (n == 0)
        return 1.0;
    const int k = std::min(wins, losses);
    double tail = 0.0;
    for (int i = 0; i <= k; ++i)
        tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
    return std::min(1.0, 2.0 * tail);
}

PairedDifference pairedDifference(const std::vector<double> &a, const std::vector<double> &b, unsigned seed)
{
    PairedDifference d;
    std::vector<double> diff;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        if (std::isfinite(a[k]) && std::isfinite(b[k]))
            diff.push_back(a[k] - b[k]);
    d.pairs = int(diff.size());
    if (diff.empty()) {
        d.mean = d.low = d.high = std::nan("");
        return d;
    }
    for (double x : diff)
        (x > 1e-12 ? d.wins : x < -1e-12 ? d.losses : d.ties)++;
    d.mean = meanOf(diff);
    d.pValue = signTestPValue(d.wins, d.losses);
    constexpr int kResamples = 10000;
    std::mt19937 rng(seed * 31u + 7u);
    std::vector<double> means(kResamples);
    for (double &m : means) {
        double sum = 0.0;
        for (size_t k = 0; k < diff.size(); ++k)
            sum += diff[rng() % diff.size()];
        m = sum / double(diff.size());
    }
    std::sort(means.begin(), means.end());
    d.low = means[size_t(0.025 * (kResamples - 1))];
    d.high = means[size_t(std::ceil(0.975 * (kResamples - 1)))];
    return d;
}

double confidenceHalfWidth(const std::vector<double> &values)
{
    const std::vector<double> v = finiteValues(values);
    if (v.size() < 2)
        return std::nan("");
    const double m = meanOf(v);
    double ss = 0.0;
    for (double x : v)
        ss += (x - m) * (x - m);
    const size_t df = v.size() - 1;
    return studentT975(int(df)) * std::sqrt(ss / double(df)) / std::sqrt(double(v.size()));
}

void summariseLearningCurves(QJsonObject &results)
{
    QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
    std::map<QString, std::vector<QJsonObject>> summariesByStart; // start -> one summary per dataset
    std::map<QString, QStringList> namesByStart;
    for (auto it = datasets.begin(); it != datasets.end(); ++it) {
        QJsonObject entry = it.value().toObject();
        QJsonObject starts = entry.value(QStringLiteral("starts")).toObject();
        for (auto s = starts.begin(); s != starts.end(); ++s) {
            const QJsonObject done = summariseStart(s.value().toObject());
            summariesByStart[s.key()].push_back(done.value(QStringLiteral("summary")).toObject());
            namesByStart[s.key()] << it.key();
            starts.insert(s.key(), done);
        }
        entry.insert(QStringLiteral("starts"), starts);
        datasets.insert(it.key(), entry);
    }
    results.insert(QStringLiteral("datasets"), datasets);
    results.insert(QStringLiteral("winner"), learningCurveWinners(summariesByStart, namesByStart));
}

} // namespace failurespot
