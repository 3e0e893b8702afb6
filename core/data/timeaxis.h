#pragma once

#include <vector>

namespace failurespot {

// Maps between a trajectory's frames (env steps, what the video shows) and its timestamps
// (policy queries, what the detector scores and labels refer to). Timestamp t was taken at
// frame envStep[t]; frame f belongs to the last timestamp taken at or before it. Without an
// envStep list the two coincide.
class TimeAxis
{
public:
    TimeAxis() = default;
    // envStep: strictly increasing frame indices, one per timestamp (may be empty);
    // frameCount: frames the trajectory shows (0 = none: navigation runs over the env steps,
    // or over the timestamps when those are unknown too).
    TimeAxis(std::vector<int> envStep, int timestampCount, int frameCount);

    int timestampCount() const { return m_timestamps; }
    int frameCount() const { return m_frames; } // what the playhead runs over, never 0 unless T is 0
    bool hasFrames() const { return m_hasFrames; }

    int frameOfTimestamp(int t) const;        // clamped to the valid ranges
    int timestampOfFrame(int frame) const;    // the timestamp the frame belongs to
    // Fractional timestamp of a frame between two queries, for a smooth playhead on the chart.
    double positionOfFrame(int frame) const;

private:
    std::vector<int> m_envStep;
    int m_timestamps = 0;
    int m_frames = 0;
    bool m_hasFrames = false;
};

} // namespace failurespot
