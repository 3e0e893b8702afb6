#include "realismcomparison.h"

#include <cmath>

namespace failurespot {

RealismVerdict compareRealismEntry(const RealismEntry &file, const RealismEntry &real, RealismChecks *checks)
{
    RealismChecks c;
    RealismVerdict v = RealismVerdict::NotAvailable;
    if (file.applicable && real.applicable && !std::isnan(file.value) && !std::isnan(real.value)
        && (file.interval.defined() || real.interval.defined())) {
        c.realInFile = file.interval.contains(real.value);
        c.fileInReal = real.interval.contains(file.value);
        v = c.realInFile || c.fileInReal ? RealismVerdict::Consistent : RealismVerdict::Inconsistent;
    }
    if (checks)
        *checks = c;
    return v;
}

RealismComparison compareRealism(const RealismSource &file, const RealismSource &real)
{
    RealismComparison c;
    c.file = file.name;
    c.real = real.name;
    const std::vector<RealismEntry> a = realismEntries(file), b = realismEntries(real);
    for (size_t k = 0; k < a.size(); ++k) {
        RealismChecks checks;
        const RealismVerdict v = compareRealismEntry(a[k], b[k], &checks);
        c.verdicts.emplace_back(a[k].key, v);
        c.checks.push_back(checks);
        if (v == RealismVerdict::Consistent) {
            ++c.consistent;
        } else if (v == RealismVerdict::Inconsistent) {
            ++c.inconsistent;
            c.inconsistentKeys << a[k].key;
        } else {
            ++c.notAvailable;
        }
    }
    return c;
}

RealismComparison compareRealism(const RealismReport &file, const RealismReport &real)
{
    return compareRealism(RealismSource{file.path, {file}}, RealismSource{real.path, {real}});
}

QString realismVerdictName(RealismVerdict v)
{
    switch (v) {
    case RealismVerdict::Consistent:
        return QStringLiteral("consistent");
    case RealismVerdict::Inconsistent:
        return QStringLiteral("inconsistent");
    case RealismVerdict::NotAvailable:
        break;
    }
    return QStringLiteral("n/a");
}

QString realismChecksName(RealismVerdict v, const RealismChecks &checks)
{
    if (v == RealismVerdict::NotAvailable)
        return QStringLiteral("n/a");
    if (checks.realInFile && checks.fileInReal)
        return QStringLiteral("both");
    if (checks.realInFile)
        return QStringLiteral("real in file");
    return checks.fileInReal ? QStringLiteral("file in real") : QStringLiteral("neither");
}

} // namespace failurespot
