#include "realismcomparison.h"

#include <cmath>

namespace failurespot {

namespace {

// The tolerances of docs/method.md, "Realism statistics": AUROCs within 7 points, the two
// fractions within 0.1, the dimension within a factor of 2.
constexpr RealismTolerance kAuroc{RealismTolerance::Absolute, 0.07};
constexpr RealismTolerance kFraction{RealismTolerance::Absolute, 0.1};
constexpr RealismTolerance kDimension{RealismTolerance::Factor, 2.0};

RealismEntry entry(RealismEntry::Format format, const QString &key, const QString &label, double value, RealismTolerance tolerance)
{
    RealismEntry e;
    e.format = format;
    e.key = key;
    e.label = label;
    e.value = value;
    e.tolerance = tolerance;
    return e;
}

} // namespace

std::vector<RealismEntry> realismEntries(const RealismReport &r)
{
    std::vector<RealismEntry> rows;
    auto seeded = [&](const QString &key, const QString &label, const SeededValue &v) {
        RealismEntry e = entry(RealismEntry::Auroc, key, label, v.mean(), kAuroc);
        e.applicable = r.early.applicable;
        e.reason = r.early.reason;
        e.definedSeeds = v.defined();
        e.perSeed = v.perSeed;
        rows.push_back(e);
    };
    for (const bool seen : {true, false}) {
        const QString set = seen ? QStringLiteral("seen") : QStringLiteral("unseen");
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            const QString q = QString::number(earlyFractions()[k]);
            seeded(QStringLiteral("early.%1.q%2").arg(set, q), QStringLiteral("1 SAFE-MLP AUROC %1, q = %2").arg(set, q),
                   seen ? r.early.seen[k] : r.early.unseen[k]);
        }
    }
    seeded(QStringLiteral("gap"), QStringLiteral("5 seen - unseen AUROC (q = 1)"), r.early.gap);
    rows.push_back(entry(RealismEntry::Share, QStringLiteral("task_share"), QStringLiteral("2 task share of variance"), r.taskShare, kFraction));
    rows.push_back(entry(RealismEntry::Count, QStringLiteral("effective_dimension"), QStringLiteral("3 effective dimension (90 %)"),
                         double(r.effectiveDimension), kDimension));
    rows.push_back(entry(RealismEntry::Share, QStringLiteral("smoothness"), QStringLiteral("4 lag-1 autocorrelation, median"),
                         r.smoothness.median, kFraction));
    for (const bool stac : {true, false}) {
        RealismEntry e = stac ? entry(RealismEntry::Auroc, QStringLiteral("stac_auroc"), QStringLiteral("6 STAC-Single AUROC"), r.action.stacAuroc, kAuroc)
                              : entry(RealismEntry::Ratio, QStringLiteral("consistency_ratio"), QStringLiteral("6 fail/success c_t, mean of deciles"),
                                      r.action.meanRatio, {});
        e.applicable = r.action.applicable;
        e.reason = r.action.reason;
        rows.push_back(e);
    }
    return rows;
}

RealismVerdict compareRealismEntry(const RealismEntry &file, const RealismEntry &real)
{
    const RealismTolerance t = file.tolerance;
    if (t.kind == RealismTolerance::None || !file.applicable || !real.applicable || std::isnan(file.value) || std::isnan(real.value))
        return RealismVerdict::NotAvailable;
    bool ok = false;
    if (t.kind == RealismTolerance::Absolute) {
        ok = std::abs(file.value - real.value) <= t.amount + 1e-12; // 7 points apart is still within 7
    } else {
        const double low = std::min(file.value, real.value), high = std::max(file.value, real.value);
        ok = high == low || (low > 0.0 && high / low <= t.amount);
    }
    return ok ? RealismVerdict::Ok : RealismVerdict::Off;
}

RealismComparison compareRealism(const RealismReport &file, const RealismReport &real)
{
    RealismComparison c;
    c.file = file.path;
    c.real = real.path;
    const std::vector<RealismEntry> a = realismEntries(file), b = realismEntries(real);
    for (size_t k = 0; k < a.size(); ++k) {
        if (a[k].tolerance.kind == RealismTolerance::None)
            continue;
        const RealismVerdict v = compareRealismEntry(a[k], b[k]);
        c.verdicts.emplace_back(a[k].key, v);
        if (v == RealismVerdict::Ok)
            ++c.ok;
        else if (v == RealismVerdict::Off) {
            ++c.off;
            c.offKeys << a[k].key;
        } else {
            ++c.notAvailable;
        }
    }
    return c;
}

QString realismVerdictName(RealismVerdict v)
{
    switch (v) {
    case RealismVerdict::Ok:
        return QStringLiteral("ok");
    case RealismVerdict::Off:
        return QStringLiteral("off");
    case RealismVerdict::NotAvailable:
        break;
    }
    return QStringLiteral("n/a");
}

} // namespace failurespot
