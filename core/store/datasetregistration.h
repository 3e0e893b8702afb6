#pragma once

#include "labelstore.h"

#include "data/rolloutdataset.h"

namespace failurespot {

std::vector<TrajectoryRecord> trajectoryRecords(const RolloutDataset &dataset);

// Registers `dataset` in `store` under its content fingerprint and returns the fingerprint.
QString registerRolloutDataset(LabelStore &store, const RolloutDataset &dataset);

} // namespace failurespot
