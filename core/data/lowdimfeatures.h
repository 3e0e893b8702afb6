#pragma once

#include "trajectory.h"

#include <H5Cpp.h>

namespace failurespot {

// A plain robomimic/LIBERO/robosuite file has no policy features (`vla/features`). Its
// representation is then what the file does record per env step: every 2-D float dataset
// with N rows in the demo group or under `obs/` (low-dimensional observations such as
// `obs/robot0_eef_pos` or `states`, proprioception, and `actions`), concatenated in sorted
// path order. Images (4-D) and zero-width datasets are left out. The first trajectory fixes
// the fields and their widths; a trajectory that lacks one, or has it with another width,
// gets a problem naming the field. Sets t.hasFeatures and dataset.featureDim/featureFields.
void scanLowDimFeatures(const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset);

// The concatenated fields of one trajectory (N x F, float). Throws FieldError.
RowMatrixXf readLowDimFeatures(const H5::Group &group, const QStringList &fields);

// One line for notices: "low-dimensional observations and actions (states 34, actions 8)".
QString describeLowDimFeatures(const DatasetInfo &dataset);

} // namespace failurespot
