#include "realismentries.h"
#include "data/notanumber.h"

#include "experiment/experimentsplit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace failurespot {

namespace {


RealismEntry entry(RealismEntry::Format format, const QString &key, const QString &label)
{
    RealismEntry e;
    e.format = format;
    e.key = key;
    e.label = label;
    return e;
}

// A mean over seeds: every replicate's per-seed values after each other.
RealismEntry seeded(const QString &key, const QString &label, const RealismSource &s, double lowest,
                    const std::function<const SeededValue &(const RealismReport &)> &of)
{
    RealismEntry e = entry(RealismEntry::Auroc, key, label);
    SeededValue pooled;
    for (const RealismReport &r : s.replicates) {
        const SeededValue &v = of(r);
        pooled.perSeed.insert(pooled.perSeed.end(), v.perSeed.begin(), v.perSeed.end());
    }
    e.value = pooled.mean();
    e.definedSeeds = pooled.defined();
    e.perSeed = pooled.perSeed;
    e.interval = seedInterval(pooled.perSeed, lowest, 1.0);
    e.intervalRule = QStringLiteral("t over %1 seeds").arg(e.definedSeeds);
    return e;
}

// A statistic of the file with a bootstrap interval: the mean over the replicates of the value
// and, per resample index, of the resampled values (NaN when any replicate's is).
RealismEntry resampled(RealismEntry::Format format, const QString &key, const QString &label, const RealismSource &s,
                       double (*value)(const RealismReport &), double RealismResample::*field, double lowest, double highest)
{
    RealismEntry e = entry(format, key, label);
    size_t count = SIZE_MAX;
    double sum = 0.0;
    for (const RealismReport &r : s.replicates) {
        sum += value(r);
        count = std::min(count, r.resamples.values.size());
    }
    e.value = sum / double(s.replicates.size());
    std::vector<double> pooled(count == SIZE_MAX ? 0 : count, 0.0);
    for (const RealismReport &r : s.replicates)
        for (size_t b = 0; b < pooled.size(); ++b)
            pooled[b] += r.resamples.values[b].*field / double(s.replicates.size());
    e.interval = bootstrapInterval(e.value, pooled, lowest, highest);
    const RealismResamples &first = s.replicates.front().resamples;
    e.intervalRule = pooled.empty() ? QStringLiteral("no resamples")
                                    : QStringLiteral("bootstrap over %1 %2 (%3 resamples)").arg(first.units).arg(first.unit).arg(pooled.size());
    return e;
}

// Not applicable in one replicate: not applicable for the source, with that replicate's reason.
void combineApplicability(RealismEntry &e, bool applicable, const QString &reason)
{
    if (e.applicable && !applicable) {
        e.applicable = false;
        e.reason = reason;
    }
}

} // namespace

std::vector<RealismEntry> realismEntries(const RealismSource &s)
{
    std::vector<RealismEntry> rows;
    bool early = true, singleTask = false, action = true;
    QString earlyReason, actionReason;
    for (const RealismReport &r : s.replicates) {
        if (early && !r.early.applicable)
            earlyReason = r.early.reason;
        early = early && r.early.applicable;
        singleTask = singleTask || r.early.singleTask;
        if (action && !r.action.applicable)
            actionReason = r.action.reason;
        action = action && r.action.applicable;
    }
    const QString oneTask = QString::fromLatin1(kNotApplicableUnseen);
    for (const bool seen : {true, false}) {
        const QString set = seen ? QStringLiteral("seen") : QStringLiteral("unseen");
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            const QString q = QString::number(earlyFractions()[k]);
            RealismEntry e = seeded(QStringLiteral("early.%1.q%2").arg(set, q), QStringLiteral("1 SAFE-MLP AUROC %1, q = %2").arg(set, q), s, 0.0,
                                    [&](const RealismReport &r) -> const SeededValue & { return seen ? r.early.seen[k] : r.early.unseen[k]; });
            combineApplicability(e, early, earlyReason);
            if (!seen)
                combineApplicability(e, !singleTask, oneTask);
            rows.push_back(e);
        }
    }
    RealismEntry gap = seeded(QStringLiteral("gap"), QStringLiteral("5 seen - unseen AUROC (q = 1)"), s, -1.0,
                              [](const RealismReport &r) -> const SeededValue & { return r.early.gap; });
    combineApplicability(gap, early, earlyReason);
    combineApplicability(gap, !singleTask, oneTask);
    rows.push_back(gap);

    const double dimension = double(s.replicates.front().featureDim);
    rows.push_back(resampled(RealismEntry::Share, QStringLiteral("task_share"), QStringLiteral("2 task share of variance"), s,
                             [](const RealismReport &r) { return r.taskShare; }, &RealismResample::taskShare, 0.0, 1.0));
    rows.push_back(resampled(RealismEntry::Count, QStringLiteral("effective_dimension"), QStringLiteral("3 effective dimension (90 %)"), s,
                             [](const RealismReport &r) { return double(r.effectiveDimension); }, &RealismResample::effectiveDimension, 0.0,
                             std::max(dimension, 0.0)));
    rows.push_back(resampled(RealismEntry::Share, QStringLiteral("smoothness"), QStringLiteral("4 lag-1 autocorrelation, median"), s,
                             [](const RealismReport &r) { return r.smoothness.median; }, &RealismResample::smoothness, -1.0, 1.0));
    RealismEntry stac = resampled(RealismEntry::Auroc, QStringLiteral("stac_auroc"), QStringLiteral("6 STAC-Single AUROC"), s,
                                  [](const RealismReport &r) { return r.action.stacAuroc; }, &RealismResample::stacAuroc, 0.0, 1.0);
    RealismEntry ratio = resampled(RealismEntry::Ratio, QStringLiteral("consistency_ratio"), QStringLiteral("6 fail/success c_t, mean of deciles"), s,
                                   [](const RealismReport &r) { return r.action.meanRatio; }, &RealismResample::meanRatio, 0.0,
                                   std::numeric_limits<double>::infinity());
    for (RealismEntry *e : {&stac, &ratio}) {
        combineApplicability(*e, action, actionReason);
        rows.push_back(*e);
    }
    for (RealismEntry &e : rows)
        if (!e.applicable) {
            e.value = kNaN;
            e.interval = undefinedInterval();
        }
    return rows;
}

std::vector<RealismEntry> realismEntries(const RealismReport &report)
{
    return realismEntries(RealismSource{report.path, {report}});
}

} // namespace failurespot
