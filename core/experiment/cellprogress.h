#pragma once

#include "data/progress.h"
#include "data/rolloutdataset.h"

#include <mutex>

namespace failurespot {

// The progress callback of a run whose cells finish on several worker threads: calls are
// serialised, finished cells counted, and a callback that once asked to stop keeps the run
// stopped (no new cell starts after that).
class CellProgress
{
public:
    CellProgress(const ProgressCallback &callback, long long done, long long total) : m_callback(callback), m_total(total), m_done(done) {}

    // False once the callback has asked to stop.
    bool report(const QString &label, bool finished)
    {
        std::lock_guard lock(m_mutex);
        if (finished)
            ++m_done;
        if (!reportProgress(m_callback, m_done, m_total, label))
            m_stopped = true;
        return !m_stopped;
    }

private:
    const ProgressCallback &m_callback;
    long long m_total;
    long long m_done;
    bool m_stopped = false;
    std::mutex m_mutex;
};

// A dataset's rows (timestamps over all trajectories), from the metadata: what a cell's time
// grows with, so runs start the largest dataset's cells first and the small ones fill the end.
inline long long datasetRows(const RolloutDataset &dataset)
{
    long long rows = 0;
    for (const TrajectoryInfo &t : dataset.trajectories())
        rows += t.numTimestamps;
    return rows;
}

} // namespace failurespot
