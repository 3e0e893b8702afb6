#pragma once

#include "active/selection.h"

#include <QString>

namespace failurespot {

// Why a trajectory is ranked where it is, for the queue's tooltip: the strategy, its score and
// the parts of the score, e.g. "entropy: U = 0.412 (mean binary entropy of p_t)" or
// "diverse: score 0.301 = U 0.412 - penalty for similarity 0.83 to those ranked above".
QString rankingExplanation(const RankedTrajectory &r, SelectionStrategy strategy);

} // namespace failurespot
