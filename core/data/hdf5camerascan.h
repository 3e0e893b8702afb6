#pragma once

#include "trajectory.h"

#include <H5Cpp.h>

namespace failurespot {

// Finds the cameras of one trajectory group: every (N, h, w, 3) uint8 dataset directly under
// obs/ (LIBERO's agentview_rgb and eye_in_hand_rgb, robomimic's agentview_image and
// robot0_eye_in_hand_image, ...), then the external videos named by the `video` attribute (the
// default camera of files with videos) and by `video_<camera>` attributes. The default camera
// comes first: obs/agentview_rgb, else obs/agentview_image, else the first in-file camera in name
// order, else `video`. Fills t.cameras, the default-camera fields of `t` and dataset.cameraNames.
// A broken default agentview dataset is a problem (loading fails); a further dataset that only
// looks like a camera is skipped with a note. Needs t.numSamples; call under hdf5::libraryMutex().
void scanCameras(const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset);

} // namespace failurespot
