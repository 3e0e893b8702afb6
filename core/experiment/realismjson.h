#pragma once

#include "experiment/realismcomparison.h"

#include <QJsonObject>

namespace failurespot {

// The realism report as JSON (`failurespot-cli realism --json`): per file every statistic with
// its per-seed values, tolerance and n/a reason, and each comparison's verdicts. AUROCs are
// fractions in [0, 1] (the text shows points); an undefined value is null.
QJsonObject realismToJson(const std::vector<RealismReport> &files, const std::vector<RealismReport> &reals,
                          const std::vector<RealismComparison> &comparisons);

} // namespace failurespot
