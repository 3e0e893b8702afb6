#include "simulatedrollouts.h"

using namespace failurespot;

namespace simulatedrollouts {

SimulationOptions options(const QString &policy, int rollouts, int tasks)
{
    SimulationOptions o;
    o.policy = policy;
    o.tasks = tasks;
    o.rolloutsPerTask = rollouts;
    o.featureDim = 16;
    o.frameSize = 0;
    o.threads = 2; // the result does not depend on it (RolloutSimulator)
    return o;
}

QString write(const QString &path, const QString &policy, int rollouts)
{
    RolloutSimulator(options(policy, rollouts)).write(path);
    return path;
}

} // namespace simulatedrollouts
