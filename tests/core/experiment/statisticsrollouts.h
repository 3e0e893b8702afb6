#pragma once

#include "experiment/experimentrunner.h"

#include <QString>

#include <functional>

// A rollout file laid out as real statistics-only data is (the pi0.5 RoboCasa files): policy
// features, three named per-step signals, outcomes and task ids; no executed actions (N, 0), no
// chunks, no frames, no timestamp labels. Failures run longer and their features and signals
// drift upward, so detectors have something to find. With a quick experiment plan for them.
namespace statisticsrollouts {

// `tasks` tasks (ids 0..tasks-1) of `rollouts` each; `failed(task, rollout)` picks the failures.
// Without `signals` the file has features and outcomes only.
QString write(const QString &path, int tasks, int rollouts, const std::function<bool(int, int)> &failed,
              bool signals = true);

// A plan over `datasets` small enough to run every method of Table 1 in seconds.
failurespot::ExperimentPlan quickPlan(const QStringList &datasets, const QString &outputDir, int seeds);

// The signal names, as the reader lists them.
inline const char *const kSignals[] = {"action_norm", "chunk_mse", "eef_z"};

} // namespace statisticsrollouts
