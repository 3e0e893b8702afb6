#include "paralleljobs.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace failurespot {

namespace {

// Sets the calling thread's OpenMP thread count for its lifetime in scope (the count is a
// per-thread setting, so a worker's never leaks into the caller's).
class ThreadCountScope
{
public:
    explicit ThreadCountScope(int threads) : m_previous(omp_get_max_threads()) { omp_set_num_threads(std::max(1, threads)); }
    ~ThreadCountScope() { omp_set_num_threads(m_previous); }
    ThreadCountScope(const ThreadCountScope &) = delete;
    ThreadCountScope &operator=(const ThreadCountScope &) = delete;

private:
    int m_previous;
};

} // namespace

JobOptions defaultJobOptions()
{
    return JobOptions{std::max(1, int(std::thread::hardware_concurrency())), 1};
}

void runParallel(const JobOptions &options, int count, const std::function<void(int)> &task)
{
    const int workers = std::min(std::max(1, options.jobs), count);
    if (workers <= 1) {
        ThreadCountScope threads(options.threadsPerJob);
        for (int i = 0; i < count; ++i)
            task(i);
        return;
    }
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex errorMutex;
    auto work = [&] {
        ThreadCountScope threads(options.threadsPerJob);
        while (!failed.load()) {
            const int i = next.fetch_add(1);
            if (i >= count)
                return;
            try {
                task(i);
            } catch (...) {
                std::lock_guard lock(errorMutex);
                if (!firstError)
                    firstError = std::current_exception();
                failed.store(true);
            }
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(size_t(workers));
    for (int w = 0; w < workers; ++w)
        threads.emplace_back(work);
    for (std::thread &t : threads)
        t.join();
    if (firstError)
        std::rethrow_exception(firstError);
}

} // namespace failurespot
