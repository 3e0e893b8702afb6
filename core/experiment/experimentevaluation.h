#pragma once

#include "experiment/experimentsplit.h"
#include "eval/metrics.h"
#include "model/datasetarrays.h"

#include <map>
#include <vector>

namespace failurespot {

// The evaluated form of trajectories `ids` with their `scores` (every id must have one): the
// ground-truth timestep labels where the data has them, else the outcome at every step.
std::vector<EvaluatedTrajectory> evaluatedTrajectories(const DatasetArrays &data, const std::vector<int> &ids,
                                                       const std::map<int, Eigen::VectorXf> &scores);

// The protocol's bands, one per alpha of standardAlphas(): calibrated on the seen-evaluation
// successes' scores with SAFE's linear quantile, as the paper reports. Empty with fewer than 4.
std::vector<ConformalBand> seenSuccessBands(const DatasetArrays &data, const ExperimentSplit &split,
                                            const std::map<int, Eigen::VectorXf> &scores,
                                            const std::vector<double> &alphas);

} // namespace failurespot
