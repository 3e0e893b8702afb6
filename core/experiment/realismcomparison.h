#pragma once

#include "experiment/realism.h"

#include <vector>

namespace failurespot {

// How close a statistic of one file must be to a real file's to count as realistic.
struct RealismTolerance
{
    enum Kind { None, Absolute, Factor } kind = None; // None: shown, never compared
    double amount = 0.0; // |a - b| <= amount, or max(a, b) / min(a, b) <= amount
};

enum class RealismVerdict { Ok, Off, NotAvailable };

// One row of the report: a statistic of one file, as shown, compared and written to JSON.
struct RealismEntry
{
    enum Format { Auroc, Share, Count, Ratio } format = Share;
    QString key;            // stable, for JSON: "early.seen.q0.25", "task_share", ...
    QString label;          // for the text table
    bool applicable = true; // false: the statistic does not exist for this file (reason says why)
    QString reason;
    double value = 0.0;     // NaN: undefined (an AUROC without both classes)
    int definedSeeds = -1;  // for means over seeds; -1 otherwise
    std::vector<double> perSeed; // the values behind that mean
    RealismTolerance tolerance;
};

// Every row of a report, in the report's order: statistic 1 (seen then unseen, each q), 5, 2,
// 3, 4, 6 (STAC AUROC, then the mean failure/success consistency ratio, which is not compared).
std::vector<RealismEntry> realismEntries(const RealismReport &report);

// n/a when either side is not applicable or undefined, or the statistic has no tolerance.
RealismVerdict compareRealismEntry(const RealismEntry &file, const RealismEntry &real);

struct RealismComparison
{
    QString file, real;
    std::vector<std::pair<QString, RealismVerdict>> verdicts; // by entry key, compared rows only
    int ok = 0, off = 0, notAvailable = 0;
    QStringList offKeys;
};

RealismComparison compareRealism(const RealismReport &file, const RealismReport &real);

QString realismVerdictName(RealismVerdict v); // "ok", "off", "n/a"

} // namespace failurespot
