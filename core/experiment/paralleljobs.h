#pragma once

#include <functional>

namespace failurespot {

// How an experiment spreads its cells over one machine's cores.
struct JobOptions
{
    // Cells computed at the same time, one worker thread each.
    int jobs = 1;
    // OpenMP threads each cell's matrix products use. A product's float sums are blocked
    // differently for different thread counts, so the same seed gives the same numbers only
    // for the same count; the number of jobs never changes them.
    int threadsPerJob = 1;
};

// The default of `experiment --jobs`: one job per core, one thread each.
JobOptions defaultJobOptions();

// Runs task(0) ... task(count - 1) on min(jobs, count) worker threads that take the next
// index as they finish, each thread with `threadsPerJob` OpenMP threads (Eigen reads its
// thread's count, so Eigen::setNbThreads must not be set). After the first task throws, no
// new task starts; the running ones finish, then that exception is rethrown here. With one
// job the tasks run on the calling thread, in order.
void runParallel(const JobOptions &options, int count, const std::function<void(int)> &task);

} // namespace failurespot
