#include "realismresampling.h"

#include "experiment/paralleljobs.h"

#include <algorithm>

namespace failurespot {

std::vector<int> resampleWeights(int units, std::mt19937 &rng)
{
    std::vector<int> weights(size_t(std::max(0, units)), 0);
    for (int k = 0; k < units; ++k)
        ++weights[size_t(rng() % unsigned(units))];
    return weights;
}

RealismResamples resampleRealism(const DatasetArrays &data, int resamples, unsigned seed, const ProgressCallback &progress)
{
    const QString label = QStringLiteral("resampling");
    if (!reportProgress(progress, 0, resamples, label))
        throw Cancelled{};
    const RealismUnits units(data, seed);
    RealismResamples r;
    r.units = units.count();
    r.seed = seed;
    r.unit = QStringLiteral("%1%2").arg(units.grouped() ? QStringLiteral("groups of ") : QString(),
                                        units.byTask() ? QStringLiteral("tasks") : QStringLiteral("trajectories"));
    std::mt19937 rng(seed);
    std::vector<std::vector<int>> weights;
    for (int b = 0; b < resamples; ++b)
        weights.push_back(resampleWeights(units.count(), rng));
    r.values.resize(size_t(std::max(0, resamples)));
    // Batches of a few resamples per worker: a 1024-wide eigen decomposition takes a fraction of
    // a second, so progress (and Ctrl+C) comes every few seconds at most.
    const JobOptions jobs = defaultJobOptions();
    const int batch = 4 * std::max(1, jobs.jobs);
    for (int start = 0; start < resamples; start += batch) {
        const int n = std::min(batch, resamples - start);
        runParallel(jobs, n, [&](int k) { r.values[size_t(start + k)] = units.statistics(weights[size_t(start + k)]); });
        if (!reportProgress(progress, start + n, resamples, label))
            throw Cancelled{};
    }
    return r;
}

} // namespace failurespot
