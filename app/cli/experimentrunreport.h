#pragma once

#include "data/progress.h"
#include "experiment/experimentrunner.h"

#include <atomic>
#include <functional>

namespace failurespot::cli {

// Runs `work` with progress on stderr (a progress callback returning false, on Ctrl+C, also
// sets `cancel`, which stops a training in progress between batches). A DataError or
// Cancelled becomes "failurespot-cli experiment: ..." and Failed; otherwise `work`'s code.
int runExperimentWork(std::atomic<bool> &cancel, const QString &whatIsKept,
                      const std::function<int(const ProgressCallback &, const std::function<void()> &finishProgress)> &work);

// On stderr: the cells computed and kept, the corrupt files recomputed and the datasets'
// load times; for a shard of several, that the results wait for `experiment merge`.
void reportExperimentRun(const ExperimentRun &run, const ShardSpec &shard, const QString &outputDir);

} // namespace failurespot::cli
