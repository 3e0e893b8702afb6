#include "realismjson.h"

#include <QJsonArray>

#include <array>
#include <cmath>

namespace failurespot {

namespace {

QJsonValue number(double v)
{
    return std::isnan(v) ? QJsonValue() : QJsonValue(v);
}

QJsonValue text(const QString &s)
{
    return s.isEmpty() ? QJsonValue() : QJsonValue(s);
}

QJsonObject statisticsJson(const std::vector<RealismEntry> &entries)
{
    QJsonObject statistics;
    for (const RealismEntry &e : entries) {
        QJsonObject o{{QStringLiteral("label"), e.label},
                      {QStringLiteral("applicable"), e.applicable},
                      {QStringLiteral("reason"), text(e.reason)},
                      {QStringLiteral("value"), number(e.value)},
                      {QStringLiteral("interval"), e.interval.defined() ? QJsonValue(QJsonArray{e.interval.low, e.interval.high}) : QJsonValue()},
                      {QStringLiteral("interval_rule"), e.applicable ? text(e.intervalRule) : QJsonValue()}};
        if (e.definedSeeds >= 0) {
            QJsonArray perSeed;
            for (double v : e.perSeed)
                perSeed.append(number(v));
            o.insert(QStringLiteral("per_seed"), perSeed);
            o.insert(QStringLiteral("defined_seeds"), e.definedSeeds);
        }
        statistics.insert(e.key, o);
    }
    return statistics;
}

QJsonObject sourceJson(const RealismSource &s)
{
    const RealismReport &first = s.replicates.front();
    int trajectories = 0, failures = 0, smoothed = 0;
    double rows = 0.0;
    QJsonArray paths, perReplicate;
    std::array<double, 10> deciles{};
    for (const RealismReport &r : s.replicates) {
        trajectories += r.trajectories;
        failures += r.failures;
        smoothed += r.smoothness.trajectories;
        rows += double(r.rows);
        paths.append(r.path);
        for (size_t b = 0; b < deciles.size(); ++b)
            deciles[b] += r.action.ratio[b] / double(s.replicates.size()); // NaN stays NaN
        if (s.replicates.size() > 1)
            perReplicate.append(QJsonObject{{QStringLiteral("path"), r.path}, {QStringLiteral("statistics"), statisticsJson(realismEntries(r))}});
    }
    QJsonArray ratio;
    for (double v : deciles)
        ratio.append(first.action.applicable ? number(v) : QJsonValue());
    QJsonObject o{{QStringLiteral("path"), s.name},
                  {QStringLiteral("replicates"), paths},
                  {QStringLiteral("trajectories"), trajectories},
                  {QStringLiteral("failures"), failures},
                  {QStringLiteral("tasks"), first.tasks},
                  {QStringLiteral("feature_dim"), first.featureDim},
                  {QStringLiteral("rows"), rows},
                  {QStringLiteral("seeds"), first.seeds},
                  {QStringLiteral("resamples"), int(first.resamples.values.size())},
                  {QStringLiteral("resample_unit"), text(first.resamples.unit)},
                  {QStringLiteral("resample_seed"), double(first.resamples.seed)},
                  {QStringLiteral("smoothness_trajectories"), smoothed},
                  {QStringLiteral("consistency_ratio_deciles"), ratio},
                  {QStringLiteral("statistics"), statisticsJson(realismEntries(s))}};
    if (!perReplicate.isEmpty())
        o.insert(QStringLiteral("per_replicate"), perReplicate);
    return o;
}

QJsonArray sourcesJson(const std::vector<RealismSource> &sources)
{
    QJsonArray a;
    for (const RealismSource &s : sources)
        a.append(sourceJson(s));
    return a;
}

} // namespace

QJsonObject realismToJson(const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                          const std::vector<RealismComparison> &comparisons)
{
    QJsonArray compared;
    for (const RealismComparison &c : comparisons) {
        QJsonObject verdicts;
        for (size_t k = 0; k < c.verdicts.size(); ++k)
            verdicts.insert(c.verdicts[k].first, QJsonObject{{QStringLiteral("verdict"), realismVerdictName(c.verdicts[k].second)},
                                                             {QStringLiteral("real_in_file"), c.checks[k].realInFile},
                                                             {QStringLiteral("file_in_real"), c.checks[k].fileInReal}});
        compared.append(QJsonObject{{QStringLiteral("file"), c.file},
                                    {QStringLiteral("real"), c.real},
                                    {QStringLiteral("verdicts"), verdicts},
                                    {QStringLiteral("consistent"), c.consistent},
                                    {QStringLiteral("inconsistent"), c.inconsistent},
                                    {QStringLiteral("not_available"), c.notAvailable},
                                    {QStringLiteral("inconsistent_statistics"), QJsonArray::fromStringList(c.inconsistentKeys)}});
    }
    QJsonArray fractions;
    for (double q : earlyFractions())
        fractions.append(q);
    return {{QStringLiteral("auroc_scale"), QStringLiteral("fraction in [0, 1]")},
            {QStringLiteral("interval_level"), 0.95},
            {QStringLiteral("early_fractions"), fractions},
            {QStringLiteral("files"), sourcesJson(files)},
            {QStringLiteral("real"), sourcesJson(reals)},
            {QStringLiteral("comparisons"), compared}};
}

} // namespace failurespot
