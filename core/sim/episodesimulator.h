#pragma once

#include "data/trajectory.h"
#include "failuremode.h"
#include "featuremap.h"
#include "framerenderer.h"
#include "policyprofile.h"
#include "tasklibrary.h"

#include <cstdint>
#include <vector>

namespace failurespot {

struct EpisodeRequest
{
    PolicyProfile policy;
    const SimTask *task = nullptr;
    int rollout = 0;                // index within the task
    std::uint64_t seed = 0;
    int stepLimit = 520;            // LIBERO-10's limit
    const FeatureMap *features = nullptr; // null: no vla/features
    // The representation model; V2 also makes a doubting policy's chunks noisier, so it
    // applies with or without features. `features`, when set, must be built for the same model.
    FeatureModel featureModel = FeatureModel::V2;
    int frameSize = 0;              // 0: no frames
    // Rendered at every env step when frameSize > 0, the default camera first.
    std::vector<SimCamera> cameras{SimCamera::AgentView};
};

// One simulated rollout with what the file cannot carry yet: the injected mode and where the
// override was active, so tests can look at the deviating segment.
struct SimulatedRollout
{
    TrajectoryInfo info;
    TrajectoryData data;
    std::vector<std::uint8_t> frames; // N x size x size x 3 RGB, empty without frames
    int frameSize = 0;
    // The cameras after the first (request.cameras[1...]), each like `frames`.
    std::vector<std::vector<std::uint8_t>> moreFrames;
    FailureMode mode = FailureMode::None;
    bool plannedSuccess = true;
    int overrideBegin = -1;         // timestamps [begin, end) whose chunks the mode replaced
    int overrideEnd = -1;
};

// Simulates one rollout. Everything random comes from a generator seeded by (seed, policy,
// task, rollout), so a rollout does not depend on which thread ran it or on its neighbours.
class EpisodeSimulator
{
public:
    static SimulatedRollout simulate(const EpisodeRequest &request);
};

} // namespace failurespot
