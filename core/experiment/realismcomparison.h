#pragma once

#include "experiment/realismentries.h"

#include <QStringList>

#include <vector>

namespace failurespot {

enum class RealismVerdict {
    Consistent,
    Inconsistent,
    NotAvailable,
};

// The two checks behind a verdict (docs/method.md, "Comparison").
struct RealismChecks
{
    bool realInFile = false; // REAL's value lies inside FILE's interval
    bool fileInReal = false; // FILE's value lies inside REAL's interval
};

// Consistent when either check holds, inconsistent when neither does; n/a when either side is
// not applicable or undefined, or neither side has an interval. `checks`, when given, receives
// both checks.
RealismVerdict compareRealismEntry(const RealismEntry &file, const RealismEntry &real, RealismChecks *checks = nullptr);

struct RealismComparison
{
    QString file, real;                                       // the sources' names
    std::vector<std::pair<QString, RealismVerdict>> verdicts; // by entry key, every row in order
    std::vector<RealismChecks> checks;                        // verdicts[k]'s checks
    int consistent = 0, inconsistent = 0, notAvailable = 0;
    QStringList inconsistentKeys;
};

RealismComparison compareRealism(const RealismSource &file, const RealismSource &real);
RealismComparison compareRealism(const RealismReport &file, const RealismReport &real);

QString realismVerdictName(RealismVerdict v); // "consistent", "inconsistent", "n/a"

// The verdict with its checks, short enough for a table cell: "both", "real in file",
// "file in real", "neither", "n/a".
QString realismChecksName(RealismVerdict v, const RealismChecks &checks);

} // namespace failurespot
