#pragma once

#include "failuretaxonomy.h"
#include "labelstore.h"

namespace failurespot {

// The store's rules for one annotation of trajectory `t` (docs/label-store.md "Validation"):
// throws StoreError(Validation) naming `database`, the trajectory and the field. The failure
// mode must be an id of `taxonomy` (retired ones included).
void validateAnnotation(const Annotation &a, const TrajectoryRecord &t, const FailureTaxonomy &taxonomy, const QString &database);

} // namespace failurespot
