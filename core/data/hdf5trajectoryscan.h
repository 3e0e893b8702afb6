#pragma once

#include "trajectory.h"

#include <H5Cpp.h>

namespace failurespot {

// Reads one trajectory group's metadata (attributes and dataset shapes, never the arrays) and
// checks that the shapes fit together. Problems are recorded in the returned info, each as a
// DataError text naming file, trajectory and field. Dataset-wide D and F are taken from the
// first trajectory that has them and checked against the rest. Call under hdf5::libraryMutex().
TrajectoryInfo scanTrajectoryGroup(const H5::Group &data, const QString &key, int index,
                                   bool native, DatasetInfo &dataset);

// The note a trajectory whose actions are (N, 0) gets; Hdf5Dataset says it once per file.
inline constexpr char kZeroWidthActionsNote[] = "actions have zero width (N, 0): no actions";

} // namespace failurespot
