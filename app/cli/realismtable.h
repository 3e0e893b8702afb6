#pragma once

#include "experiment/realismcomparison.h"

#include <QTextStream>

namespace failurespot::cli {

// The realism report as text: one column per FILE (or group of replicates) and per REAL, each
// value with its 95 % interval, one verdict column per (FILE, REAL) pair, then the consistency
// ratio per decile, the n/a reasons and a summary line per pair.
void printRealismTable(QTextStream &stream, const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                       const std::vector<RealismComparison> &comparisons);

// The same as a Markdown table with the same notes below it (`realism --markdown`), for the
// docs to include verbatim.
void printRealismMarkdown(QTextStream &stream, const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                          const std::vector<RealismComparison> &comparisons);

} // namespace failurespot::cli
