#include "learningcurvesummary.h"

#include "experiment/jsonfiles.h"
#include "experiment/learningcurvereport.h"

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

// One strategy's seeds: labels and per-metric values per round.
struct SeedCurve
{
    std::vector<double> labels;
    std::map<QString, std::vector<double>> values;
};

std::map<int, SeedCurve> seedCurves(const QJsonObject &bySeed)
{
    std::map<int, SeedCurve> curves;
    for (auto it = bySeed.begin(); it != bySeed.end(); ++it) {
        SeedCurve c;
        for (const QJsonValue &p : it.value().toObject().value(QStringLiteral("points")).toArray()) {
            c.labels.push_back(p.toObject().value(QStringLiteral("labels")).toDouble());
            for (const QString &m : learningCurveSummaryMetrics())
                c.values[m].push_back(pointValue(p.toObject(), m));
        }
        curves[it.key().toInt()] = std::move(c);
    }
    return curves;
}

QJsonObject summariseStart(QJsonObject start)
{
    const QJsonObject curves = start.value(QStringLiteral("curves")).toObject();
    std::map<QString, std::map<int, SeedCurve>> all;
    for (auto it = curves.begin(); it != curves.end(); ++it)
        all[it.key()] = seedCurves(it.value().toObject());
    const auto random = all.find(QStringLiteral("random"));
    QJsonObject mean, ci, summary;
    for (const auto &[strategy, seeds] : all) {
        size_t rounds = SIZE_MAX;
        for (const auto &[seed, c] : seeds)
            rounds = std::min(rounds, c.labels.size());
        QJsonObject m, h, s;
        std::vector<double> labelsMean;
        for (size_t r = 0; r < rounds; ++r) {
            std::vector<double> at;
            for (const auto &[seed, c] : seeds)
                at.push_back(c.labels[r]);
            labelsMean.push_back(meanOf(at));
        }
        m.insert(QStringLiteral("labels"), array(labelsMean));
        for (const QString &metric : learningCurveSummaryMetrics()) {
            std::vector<double> perRoundMean, perRoundCi, area, toTarget, randomToTarget, randomArea;
            for (size_t r = 0; r < rounds; ++r) {
                std::vector<double> at;
                for (const auto &[seed, c] : seeds)
                    at.push_back(c.values.at(metric)[r]);
                perRoundMean.push_back(meanOf(at));
                perRoundCi.push_back(confidenceHalfWidth(at));
            }
            int notReached = 0;
            for (const auto &[seed, c] : seeds) {
                const std::vector<double> &v = c.values.at(metric);
                area.push_back(normalisedArea(c.labels, v));
                const SeedCurve *reference = nullptr;
                if (random != all.end() && random->second.count(seed))
                    reference = &random->second.at(seed);
                const std::vector<double> &rv = reference ? reference->values.at(metric) : v;
                const double target = 0.95 * rv.back();
                double labels = labelsToReach(c.labels, v, target);
                if (labels < 0) {
                    ++notReached;
                    labels = c.labels.back();
                }
                toTarget.push_back(labels);
                if (reference) {
                    randomArea.push_back(normalisedArea(reference->labels, rv));
                    const double r = labelsToReach(reference->labels, rv, target);
                    randomToTarget.push_back(r < 0 ? reference->labels.back() : r);
                }
            }
            double sum = 0.0, randomSum = 0.0;
            for (size_t k = 0; k < randomToTarget.size(); ++k) {
                sum += toTarget[k];
                randomSum += randomToTarget[k];
            }
            QJsonObject one{{QStringLiteral("area"), QJsonObject{{QStringLiteral("values"), array(area)},
                                                                 {QStringLiteral("mean"), jsonNumber(meanOf(area))},
                                                                 {QStringLiteral("ci95"), jsonNumber(confidenceHalfWidth(area))}}},
                            {QStringLiteral("labels_to_95"), QJsonObject{{QStringLiteral("values"), array(toTarget)},
                                                                         {QStringLiteral("not_reached"), notReached},
                                                                         {QStringLiteral("ratio_to_random"),
                                                                          jsonNumber(randomSum > 0 ? sum / randomSum : std::nan(""))}}}};
            if (!randomArea.empty()) {
                const PairedDifference d = pairedDifference(area, randomArea);
                one.insert(QStringLiteral("vs_random"),
                           QJsonObject{{QStringLiteral("pairs"), d.pairs}, {QStringLiteral("wins"), d.wins},
                                       {QStringLiteral("losses"), d.losses}, {QStringLiteral("ties"), d.ties},
                                       {QStringLiteral("mean"), jsonNumber(d.mean)}, {QStringLiteral("low"), jsonNumber(d.low)},
                                       {QStringLiteral("high"), jsonNumber(d.high)}, {QStringLiteral("sign_test_p"), jsonNumber(d.pValue)}});
            }
            s.insert(metric, one);
            m.insert(metric, array(perRoundMean));
            h.insert(metric, array(perRoundCi));
        }
        mean.insert(strategy, m);
        ci.insert(strategy, h);
        summary.insert(strategy, s);
    }
    start.insert(QStringLiteral("mean"), mean);
    start.insert(QStringLiteral("ci95"), ci);
    start.insert(QStringLiteral("summary"), summary);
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
    // Two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom, then the normal's.
    static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                               2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                               2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
    std::vector<double> v;
    for (double x : values)
        if (std::isfinite(x))
            v.push_back(x);
    if (v.size() < 2)
        return std::nan("");
    const double m = meanOf(v);
    double ss = 0.0;
    for (double x : v)
        ss += (x - m) * (x - m);
    const size_t df = v.size() - 1;
    return (df <= 30 ? t[df - 1] : 1.96) * std::sqrt(ss / double(df)) / std::sqrt(double(v.size()));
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
