#pragma once

#include <QString>

#include <functional>

namespace failurespot {

// Long-running work in core/ reports through this callback: `done` of `total` units with a
// short label. Returning false asks the work to stop as soon as it safely can; the function
// then throws Cancelled and leaves nothing half-written behind.
using ProgressCallback = std::function<bool(long long done, long long total, const QString &label)>;

struct Cancelled
{
};

inline bool reportProgress(const ProgressCallback &progress, long long done, long long total,
                           const QString &label)
{
    return !progress || progress(done, total, label);
}

} // namespace failurespot
