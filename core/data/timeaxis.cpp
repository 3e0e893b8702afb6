#include "timeaxis.h"

#include <algorithm>

namespace failurespot {

TimeAxis::TimeAxis(std::vector<int> envStep, int timestampCount, int frameCount)
    : m_envStep(std::move(envStep)), m_timestamps(std::max(0, timestampCount)), m_hasFrames(frameCount > 0)
{
    if (int(m_envStep.size()) != m_timestamps)
        m_envStep.clear(); // an inconsistent list is not trusted: fall back to identity
    if (frameCount > 0)
        m_frames = frameCount;
    else if (!m_envStep.empty())
        m_frames = m_envStep.back() + 1;
    else
        m_frames = m_timestamps;
}

int TimeAxis::frameOfTimestamp(int t) const
{
    if (m_timestamps == 0 || m_frames == 0)
        return 0;
    t = std::clamp(t, 0, m_timestamps - 1);
    const int frame = m_envStep.empty() ? t : m_envStep[size_t(t)];
    return std::clamp(frame, 0, m_frames - 1);
}

int TimeAxis::timestampOfFrame(int frame) const
{
    if (m_timestamps == 0)
        return 0;
    if (m_envStep.empty())
        return std::clamp(frame, 0, m_timestamps - 1);
    const auto after = std::upper_bound(m_envStep.begin(), m_envStep.end(), frame);
    return std::max(0, int(after - m_envStep.begin()) - 1);
}

double TimeAxis::positionOfFrame(int frame) const
{
    const int t = timestampOfFrame(frame);
    if (m_envStep.empty() || t + 1 >= m_timestamps)
        return double(t);
    const int from = m_envStep[size_t(t)], to = m_envStep[size_t(t) + 1];
    const double within = std::clamp(double(frame - from) / double(to - from), 0.0, 1.0);
    return double(t) + within;
}

} // namespace failurespot
