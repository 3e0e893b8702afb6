#pragma once

#include "store/annotation.h"

#include <QString>

#include <map>
#include <vector>

namespace failurespot {

// The one rule for which label of a trajectory counts: trains the workbench's detector, takes a
// place in team mode's leases, is revealed by the learning curves and analysed by `modes`.
//
// - A label counts when it is finished (status "labeled" or "needs review": a flagged label
//   keeps counting until a reviewer changes it, so leases and training agree) and has an outcome.
// - When several annotators labeled a trajectory, the viewer's own counting label wins (an
//   annotator trains on what they see on screen); otherwise the newest counting label by
//   `updated`, ties to the lower annotation id (the earlier write), so every client agrees.
bool labelCounts(const Annotation &annotation);

// The counting label per trajectory key of `annotations` (any datasets' keys mixed is fine: keys
// are compared as given). `viewer` empty: the newest counting label of anyone.
std::map<QString, Annotation> countingLabels(const std::vector<Annotation> &annotations, const QString &viewer = {});

// Whether `candidate` replaces `current` as the counting label of one trajectory for `viewer`.
bool preferLabel(const Annotation &candidate, const Annotation &current, const QString &viewer);

} // namespace failurespot
