#include "policyprofile.h"

#include <algorithm>

namespace failurespot {

double PolicyProfile::failureProbability(double difficulty) const
{
    return std::clamp((1.0 - targetSuccess) * difficulty, 0.0, 0.95);
}

std::optional<PolicyProfile> PolicyProfile::byName(const QString &name)
{
    // Success rates are the LIBERO-10 numbers the issue asks for; the mixes make each policy's
    // characteristic failure the most common one.
    if (name == QLatin1String("pi0"))
        return PolicyProfile{name, 50, 5, 0.814, 0.12, {0.45, 0.15, 0.15, 0.25}};
    if (name == QLatin1String("pi0-fast"))
        return PolicyProfile{name, 10, 5, 0.614, 0.10, {0.20, 0.10, 0.45, 0.25}};
    if (name == QLatin1String("openvla"))
        return PolicyProfile{name, 1, 1, 0.538, 0.08, {0.20, 0.45, 0.15, 0.20}};
    return std::nullopt;
}

QStringList PolicyProfile::names()
{
    return {QStringLiteral("pi0"), QStringLiteral("pi0-fast"), QStringLiteral("openvla")};
}

} // namespace failurespot
