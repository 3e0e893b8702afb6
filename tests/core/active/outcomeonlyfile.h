#pragma once

// A native rollout file like ../shared/data/act-so101: features, executed actions, outcomes and
// per-step ground truth, but no action chunks and no chunk_mse/action_norm signals,
// so weak supervision has nothing to read.

#include "data/rolloutwriter.h"

#include <QString>

#include <cmath>
#include <vector>

namespace failurespot::testing {

struct OutcomeOnlyTrajectory
{
    int length = 20;
    bool failed = false;
    int tDev = -1; // ground truth onset for a failure, -1 = none
};

// Features: 4 columns of smooth noise, plus one that steps up at t_dev in failures, so a
// detector can learn something.
inline QString writeOutcomeOnlyFile(const QString &path, const std::vector<OutcomeOnlyTrajectory> &trajectories)
{
    DatasetInfo info;
    info.policy = QStringLiteral("act");
    RolloutWriter writer(path, info);
    for (size_t i = 0; i < trajectories.size(); ++i) {
        const OutcomeOnlyTrajectory &o = trajectories[i];
        TrajectoryInfo t;
        t.key = QStringLiteral("demo_%1").arg(i);
        t.taskId = 0;
        t.task = QStringLiteral("pick the cube");
        t.hasSuccess = true; // the writer records an outcome always
        t.success = !o.failed;
        t.numSamples = o.length;
        t.hasGroundTruth = true;
        t.gtTDev = o.failed ? o.tDev : -1;
        TrajectoryData d;
        d.actionDim = 2;
        d.actions.resize(o.length, 2);
        d.features.resize(o.length, 5);
        for (int r = 0; r < o.length; ++r) {
            d.envStep.push_back(r);
            for (int c = 0; c < 4; ++c)
                d.features(r, c) = std::sin(0.3f * float(r) + float(c + int(i)));
            d.features(r, 4) = o.failed && o.tDev >= 0 && r >= o.tDev ? 2.0f : 0.0f;
            d.actions(r, 0) = d.features(r, 0);
            d.actions(r, 1) = d.features(r, 1);
        }
        writer.writeTrajectory(t, d);
    }
    writer.finish();
    return path;
}

} // namespace failurespot::testing
