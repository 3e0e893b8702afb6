#pragma once

#include "rolloutdataset.h"

#include <opencv2/core.hpp>

#include <vector>

namespace failurespot {

struct ContactSheetOptions
{
    int columns = 8;  // frames per trajectory, evenly spaced over its env steps
    int scale = 2;    // each frame enlarged by this integer factor (nearest neighbour)
};

// One row per trajectory: its key, outcome and ground truth on the left, frames after it.
// Frames at or after the ground-truth onset get a red border (green after a recovery), so a
// reader sees where the deviation starts. RGB, 8-bit. Throws DataError.
cv::Mat makeContactSheet(const RolloutDataset &dataset, const std::vector<int> &trajectories,
                         const ContactSheetOptions &options = {});

// A failed (or recovered) trajectory per failure mode found in gt_mode, plus one clean
// success: the sheet the simulator docs show.
std::vector<int> onePerFailureMode(const RolloutDataset &dataset);

} // namespace failurespot
