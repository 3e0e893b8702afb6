#include "realismjson.h"

#include <QJsonArray>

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

QJsonObject toleranceJson(const RealismTolerance &t)
{
    if (t.kind == RealismTolerance::None)
        return {{QStringLiteral("kind"), QStringLiteral("not compared")}};
    return {{QStringLiteral("kind"), t.kind == RealismTolerance::Absolute ? QStringLiteral("absolute") : QStringLiteral("factor")},
            {QStringLiteral("amount"), t.amount}};
}

QJsonObject reportJson(const RealismReport &r)
{
    QJsonObject statistics;
    for (const RealismEntry &e : realismEntries(r)) {
        QJsonObject o{{QStringLiteral("label"), e.label},
                      {QStringLiteral("applicable"), e.applicable},
                      {QStringLiteral("reason"), text(e.reason)},
                      {QStringLiteral("value"), e.applicable ? number(e.value) : QJsonValue()},
                      {QStringLiteral("tolerance"), toleranceJson(e.tolerance)}};
        if (e.definedSeeds >= 0) {
            QJsonArray perSeed;
            for (double v : e.perSeed)
                perSeed.append(number(v));
            o.insert(QStringLiteral("per_seed"), perSeed);
            o.insert(QStringLiteral("defined_seeds"), e.definedSeeds);
        }
        statistics.insert(e.key, o);
    }
    QJsonArray deciles;
    for (double v : r.action.ratio)
        deciles.append(r.action.applicable ? number(v) : QJsonValue());
    return {{QStringLiteral("path"), r.path},
            {QStringLiteral("trajectories"), r.trajectories},
            {QStringLiteral("failures"), r.failures},
            {QStringLiteral("tasks"), r.tasks},
            {QStringLiteral("feature_dim"), r.featureDim},
            {QStringLiteral("rows"), double(r.rows)},
            {QStringLiteral("seeds"), r.seeds},
            {QStringLiteral("smoothness_trajectories"), r.smoothness.trajectories},
            {QStringLiteral("consistency_ratio_deciles"), deciles},
            {QStringLiteral("statistics"), statistics}};
}

QJsonArray reportsJson(const std::vector<RealismReport> &reports)
{
    QJsonArray a;
    for (const RealismReport &r : reports)
        a.append(reportJson(r));
    return a;
}

} // namespace

QJsonObject realismToJson(const std::vector<RealismReport> &files, const std::vector<RealismReport> &reals,
                          const std::vector<RealismComparison> &comparisons)
{
    QJsonArray compared;
    for (const RealismComparison &c : comparisons) {
        QJsonObject verdicts;
        for (const auto &[key, v] : c.verdicts)
            verdicts.insert(key, realismVerdictName(v));
        compared.append(QJsonObject{{QStringLiteral("file"), c.file},
                                    {QStringLiteral("real"), c.real},
                                    {QStringLiteral("verdicts"), verdicts},
                                    {QStringLiteral("ok"), c.ok},
                                    {QStringLiteral("off"), c.off},
                                    {QStringLiteral("not_available"), c.notAvailable},
                                    {QStringLiteral("off_statistics"), QJsonArray::fromStringList(c.offKeys)}});
    }
    QJsonArray fractions;
    for (double q : earlyFractions())
        fractions.append(q);
    return {{QStringLiteral("auroc_scale"), QStringLiteral("fraction in [0, 1]")},
            {QStringLiteral("early_fractions"), fractions},
            {QStringLiteral("files"), reportsJson(files)},
            {QStringLiteral("real"), reportsJson(reals)},
            {QStringLiteral("comparisons"), compared}};
}

} // namespace failurespot
