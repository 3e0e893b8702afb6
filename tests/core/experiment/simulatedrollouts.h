#pragma once

#include "sim/rolloutsimulator.h"

#include <QString>

// The simulated files the experiment suites run their methods on: no frames and 16 policy
// features per step, so a runner trains every method on them in seconds.
namespace simulatedrollouts {

// `policy` (pi0, pi0-fast, openvla) on the first `tasks` tasks, `rollouts` rollouts each.
failurespot::SimulationOptions options(const QString &policy, int rollouts, int tasks = 10);

// Writes those rollouts to `path` and returns the path.
QString write(const QString &path, const QString &policy, int rollouts);

} // namespace simulatedrollouts
