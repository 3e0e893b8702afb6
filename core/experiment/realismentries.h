#pragma once

#include "experiment/realism.h"
#include "experiment/realisminterval.h"

#include <vector>

namespace failurespot {

// One column of the realism report: one file, or replicate files of one source (the same
// simulator run with different --seed) whose statistics are pooled.
struct RealismSource
{
    QString name;
    std::vector<RealismReport> replicates; // at least one
};

// One row of the report: a statistic of one source with its 95 % interval, as shown, compared
// and written to JSON.
struct RealismEntry
{
    enum Format { Auroc, Share, Count, Ratio } format = Share;
    QString key;            // stable, for JSON: "early.seen.q0.25", "task_share", ...
    QString label;          // for the tables
    bool applicable = true; // false: the statistic does not exist for this file (reason says why)
    QString reason;
    double value = 0.0;     // NaN: undefined (an AUROC without both classes)
    RealismInterval interval = undefinedInterval();
    QString intervalRule;   // how the interval was made: "t over 9 seeds", "bootstrap over 10 tasks"
    int definedSeeds = -1;  // for means over seeds; -1 otherwise
    std::vector<double> perSeed; // the values behind that mean (replicates after each other)
};

// Every row of a source, in the report's order: statistic 1 (seen then unseen, each q), 5, 2,
// 3, 4, 6 (STAC AUROC, then the mean failure/success consistency ratio). Replicates pool as
// docs/method.md says: 1 and 5 over every replicate's seeds; 2, 3, 4 and 6 the mean over the
// replicates, each bootstrap resample the mean of the replicates' resample of that index.
std::vector<RealismEntry> realismEntries(const RealismSource &source);
std::vector<RealismEntry> realismEntries(const RealismReport &report);

} // namespace failurespot
