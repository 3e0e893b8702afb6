#pragma once

#include "experiment/experimentmethods.h"
#include "experiment/transferhead.h"

#include "model/taskprojection.h"

namespace failurespot {

// Family 3 (docs/method.md, "Removing task identity"), the variant that needs nothing of a new
// task: iterative nullspace projection (INLP, Ravfogel et al. 2020; core/model/taskprojection,
// the implementation the product's TaskProject-MLP runs too). On the training tasks'
// early-window rows (z-scored), a ridge classifier of the task is fitted, its directions are
// projected out, and again, until at most F/4 are removed; the failure head then sees every
// row z-scored by the training rows and projected.

// The projection fitted on the early-window rows of `train`.
TaskProjection fitEarlyWindowProjection(const DatasetArrays &data, const std::vector<int> &train);

// TaskProject-MLP as a candidate: the projection and the head fitted on `train`'s outcomes.
// Holds `data` and `options` by reference.
FitAndScore taskProjectedCandidate(const DatasetArrays &data, const ExperimentOptions &options);

// "TaskProject-MLP".
MethodOutput runTaskProjectedHead(const DatasetArrays &data, const ExperimentSplit &split, const ExperimentOptions &options);

} // namespace failurespot
