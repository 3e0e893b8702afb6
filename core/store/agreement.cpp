#include "agreement.h"

#include "data/timesteplabels.h"

#include <QJsonArray>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace failurespot {

namespace {

// counts[a][b]: items rater A labeled a and rater B labeled b (0 = fine, 1 = failing).
using Table = std::array<std::array<long long, 2>, 2>;

void addTable(Table &into, const Table &from)
{
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            into[a][b] += from[a][b];
}

long long total(const Table &t)
{
    return t[0][0] + t[0][1] + t[1][0] + t[1][1];
}

double observed(const Table &t)
{
    const long long n = total(t);
    return n ? double(t[0][0] + t[1][1]) / double(n) : 0.0;
}

std::optional<double> kappa(const Table &t)
{
    const double n = double(total(t));
    if (n == 0)
        return std::nullopt;
    const double po = observed(t);
    const double a1 = double(t[1][0] + t[1][1]) / n, b1 = double(t[0][1] + t[1][1]) / n;
    const double pe = a1 * b1 + (1.0 - a1) * (1.0 - b1);
    // Both raters used one class throughout: kappa is 0/0, undefined rather than perfect.
    if (std::abs(1.0 - pe) < 1e-12)
        return std::nullopt;
    return (po - pe) / (1.0 - pe);
}

std::optional<double> mean(const std::vector<double> &v)
{
    if (v.empty())
        return std::nullopt;
    double sum = 0.0;
    for (double x : v)
        sum += x;
    return sum / double(v.size());
}

std::optional<double> median(std::vector<double> v)
{
    if (v.empty())
        return std::nullopt;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

QJsonValue orNull(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}

} // namespace

AgreementReport computeAgreement(const LabelSet &labels)
{
    AgreementReport report;
    Table pooled{};
    std::vector<double> allDiffs;
    for (const QString &dataset : labels.datasets) {
        for (const TrajectoryRecord &t : labels.trajectoriesOf(dataset)) {
            std::map<QString, const Annotation *> byAnnotator; // sorted by name
            for (const Annotation &a : labels.annotations)
                if (a.dataset == dataset && a.trajectory == t.key && a.status == AnnotationStatus::Labeled && a.outcome)
                    byAnnotator[a.annotator] = &a;
            if (byAnnotator.size() < 2)
                continue;
            TrajectoryAgreement ta;
            ta.dataset = dataset;
            ta.trajectory = t.key;
            ta.length = t.length;
            std::vector<const Annotation *> list;
            std::vector<Eigen::VectorXf> steps;
            for (const auto &[name, a] : byAnnotator) {
                ta.annotators << name;
                list.push_back(a);
                steps.push_back(timestepLabels(t.length, *a->outcome == Outcome::Failure, a->tDev, a->tRec));
            }
            Table table{};
            std::vector<double> diffs;
            for (size_t i = 0; i < list.size(); ++i)
                for (size_t j = i + 1; j < list.size(); ++j) {
                    if (list[i]->tDev >= 0 && list[j]->tDev >= 0)
                        diffs.push_back(std::abs(double(list[i]->tDev - list[j]->tDev)));
                    for (int s = 0; s < t.length; ++s)
                        ++table[steps[i][s] > 0.5f ? 1 : 0][steps[j][s] > 0.5f ? 1 : 0];
                }
            ta.onsetPairs = int(diffs.size());
            ta.meanTDevDiff = mean(diffs);
            ta.medianTDevDiff = median(diffs);
            ta.kappa = kappa(table);
            ta.observedAgreement = observed(table);
            addTable(pooled, table);
            allDiffs.insert(allDiffs.end(), diffs.begin(), diffs.end());
            report.trajectories.push_back(ta);
        }
    }
    report.onsetPairs = int(allDiffs.size());
    report.meanTDevDiff = mean(allDiffs);
    report.medianTDevDiff = median(allDiffs);
    report.kappa = kappa(pooled);
    report.observedAgreement = observed(pooled);
    report.items = total(pooled);
    return report;
}

QJsonObject agreementToJson(const AgreementReport &report)
{
    QJsonArray trajectories;
    for (const TrajectoryAgreement &t : report.trajectories)
        trajectories.append(QJsonObject{
            {QStringLiteral("dataset"), t.dataset},
            {QStringLiteral("trajectory"), t.trajectory},
            {QStringLiteral("length"), t.length},
            {QStringLiteral("annotators"), QJsonArray::fromStringList(t.annotators)},
            {QStringLiteral("onset_pairs"), t.onsetPairs},
            {QStringLiteral("mean_t_dev_diff"), orNull(t.meanTDevDiff)},
            {QStringLiteral("median_t_dev_diff"), orNull(t.medianTDevDiff)},
            {QStringLiteral("kappa"), orNull(t.kappa)},
            {QStringLiteral("observed_agreement"), t.observedAgreement},
        });
    return QJsonObject{
        {QStringLiteral("trajectories"), trajectories},
        {QStringLiteral("overall"), QJsonObject{
            {QStringLiteral("trajectories"), int(report.trajectories.size())},
            {QStringLiteral("onset_pairs"), report.onsetPairs},
            {QStringLiteral("mean_t_dev_diff"), orNull(report.meanTDevDiff)},
            {QStringLiteral("median_t_dev_diff"), orNull(report.medianTDevDiff)},
            {QStringLiteral("kappa"), orNull(report.kappa)},
            {QStringLiteral("observed_agreement"), report.observedAgreement},
            {QStringLiteral("items"), double(report.items)},
        }},
    };
}

} // namespace failurespot
