#include "annotationcost.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

constexpr double kLongestPlausibleSeconds = 600.0;

} // namespace

AnnotationCostModel defaultCostModel()
{
    AnnotationCostModel m;
    m.source = QStringLiteral("default");
    return m;
}

AnnotationCostModel fitCostModel(const std::vector<RecordedCost> &records)
{
    std::vector<RecordedCost> usable;
    for (const RecordedCost &r : records)
        if (std::isfinite(r.seconds) && r.seconds > 0.0 && r.seconds <= kLongestPlausibleSeconds && r.timestepsWatched > 0)
            usable.push_back(r);
    if (int(usable.size()) < kMinimumCostSamples)
        return defaultCostModel();
    double mx = 0.0, my = 0.0;
    for (const RecordedCost &r : usable) {
        mx += r.timestepsWatched;
        my += r.seconds;
    }
    const double n = double(usable.size());
    mx /= n;
    my /= n;
    double sxx = 0.0, sxy = 0.0;
    for (const RecordedCost &r : usable) {
        sxx += (r.timestepsWatched - mx) * (r.timestepsWatched - mx);
        sxy += (r.timestepsWatched - mx) * (r.seconds - my);
    }
    if (!(sxx > 0.0))
        return defaultCostModel();
    AnnotationCostModel m;
    m.secondsPerTimestep = sxy / sxx;
    m.fixedSeconds = my - m.secondsPerTimestep * mx;
    if (m.secondsPerTimestep < 0.0) { // longer trajectories are not cheaper: all fixed
        m.secondsPerTimestep = 0.0;
        m.fixedSeconds = my;
    } else if (m.fixedSeconds < 0.0) { // through the origin
        double sx2 = 0.0, sxy0 = 0.0;
        for (const RecordedCost &r : usable) {
            sx2 += double(r.timestepsWatched) * r.timestepsWatched;
            sxy0 += double(r.timestepsWatched) * r.seconds;
        }
        m.fixedSeconds = 0.0;
        m.secondsPerTimestep = sxy0 / sx2;
    }
    m.samples = int(usable.size());
    m.source = QStringLiteral("fitted on %1 labels").arg(m.samples);
    return m;
}

} // namespace failurespot
