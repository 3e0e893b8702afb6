#pragma once

#include "experiment/realismcomparison.h"

#include <QTextStream>

namespace failurespot::cli {

// The realism report as text: one column per FILE and per REAL, one verdict column per
// (FILE, REAL) pair, then the consistency ratio per decile, the n/a reasons and a summary line
// per pair.
void printRealismTable(QTextStream &stream, const std::vector<RealismReport> &files, const std::vector<RealismReport> &reals,
                       const std::vector<RealismComparison> &comparisons);

} // namespace failurespot::cli
