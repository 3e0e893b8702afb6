#pragma once

#include "failuremode.h"

#include <QString>
#include <QStringList>

#include <array>
#include <optional>

namespace failurespot {

// How one simulated VLA policy behaves: its chunking (H predicted, K executed), how often it
// fails (calibrated so the mean over the ten tasks matches the published LIBERO-10 success
// rate), and which failure modes dominate.
struct PolicyProfile
{
    QString name;
    int chunkSize = 1;  // H
    int execSteps = 1;  // K
    double targetSuccess = 1.0;
    double recoveredShare = 0.1; // of the successes, how many pass through a recovered deviation
    // Weights of RepeatedGrasp, Stagnation, Swinging, Drop (indices 1..4 of FailureMode).
    std::array<double, 4> modeMix{0.25, 0.25, 0.25, 0.25};

    // Failure probability on a task of the given difficulty (difficulties average 1).
    double failureProbability(double difficulty) const;

    static std::optional<PolicyProfile> byName(const QString &name);
    static QStringList names();
};

} // namespace failurespot
