#pragma once

#include "experiment/realismcomparison.h"

#include <QJsonObject>

namespace failurespot {

// The realism report as JSON (`failurespot-cli realism --json`): per source (a FILE, a group of
// replicates, a REAL) every statistic with its 95 % interval, how it was made, its per-seed
// values and n/a reason, each replicate's own statistics when there are several, and each
// comparison's verdicts with both checks. AUROCs are fractions in [0, 1] (the tables show
// points); an undefined value or interval is null.
QJsonObject realismToJson(const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                          const std::vector<RealismComparison> &comparisons);

} // namespace failurespot
