#include "detectionoutcome.h"

namespace failurespot {

QString detectionOutcomeName(DetectionOutcome outcome)
{
    switch (outcome) {
    case DetectionOutcome::Unknown: return QStringLiteral("unknown");
    case DetectionOutcome::CorrectSilence: return QStringLiteral("no alarm (correct)");
    case DetectionOutcome::FalseAlarm: return QStringLiteral("false alarm");
    case DetectionOutcome::MissedFailure: return QStringLiteral("missed failure");
    case DetectionOutcome::EarlyOnset: return QStringLiteral("early onset");
    case DetectionOutcome::LateOnset: return QStringLiteral("late onset");
    case DetectionOutcome::OnTime: return QStringLiteral("on time");
    }
    return {};
}

DetectionOutcome classifyDetection(std::optional<bool> failed, int tDev, int tau, int tolerance)
{
    if (!failed)
        return DetectionOutcome::Unknown;
    if (!*failed)
        return tau < 0 ? DetectionOutcome::CorrectSilence : DetectionOutcome::FalseAlarm;
    if (tau < 0)
        return DetectionOutcome::MissedFailure;
    if (tDev < 0)
        return DetectionOutcome::OnTime;
    if (tau < tDev - tolerance)
        return DetectionOutcome::EarlyOnset;
    if (tau > tDev + tolerance)
        return DetectionOutcome::LateOnset;
    return DetectionOutcome::OnTime;
}

} // namespace failurespot
