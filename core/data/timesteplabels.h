#pragma once

#include <Eigen/Core>

namespace failurespot {

// The method's per-timestep labels: a failed trajectory is 1 for t >= t_dev; a recovered
// success 1 for t_dev <= t < t_rec; a clean success 0 everywhere. t_dev = -1 means no onset.
// In data/, the bottom layer, because the label store (agreement) reads labels this way too and
// must not depend on the detectors' layer.
Eigen::VectorXf timestepLabels(int T, bool failed, int tDev, int tRec);

} // namespace failurespot
