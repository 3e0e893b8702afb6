#pragma once

#include <QString>

#include <vector>

namespace failurespot {

// What labeling one trajectory costs the annotator, in seconds: a fixed part (open it, decide,
// mark, save) plus a part per timestep watched. Fitted by least squares from the store's
// recorded (seconds, timesteps watched) when there are enough, else the documented default
// (docs/method.md, "Cost in annotator time").
struct AnnotationCostModel
{
    double fixedSeconds = 20.0;
    double secondsPerTimestep = 0.25;
    int samples = 0;      // labels the fit used; 0 for the default
    QString source;       // "default" or "fitted on N labels"

    // Predicted seconds for a trajectory whose annotator watches `timesteps` timesteps (before
    // labeling, the whole trajectory: its length).
    double seconds(int timesteps) const { return fixedSeconds + secondsPerTimestep * double(timesteps); }
};

// One recorded label: how long it took and how much of the trajectory was watched.
struct RecordedCost
{
    double seconds = 0.0;
    int timestepsWatched = 0;
};

// At least this many usable records (seconds > 0, timesteps > 0) before the store's times
// replace the default.
inline constexpr int kMinimumCostSamples = 10;

AnnotationCostModel defaultCostModel();

// Ordinary least squares of seconds on timesteps watched over the usable records, after
// dropping records above 10 minutes (an annotator who walked away). Falls back to the default
// with fewer than kMinimumCostSamples records or when the timesteps do not vary; a negative
// fitted part is clamped to 0 and the other refitted, so no trajectory costs nothing or less.
AnnotationCostModel fitCostModel(const std::vector<RecordedCost> &records);

} // namespace failurespot
