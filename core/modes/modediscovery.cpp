#include "modediscovery.h"

#include "modes/modefeatures.h"

#include "data/rolloutdataset.h"
#include "signals/actionsignals.h"

#include <cmath>

namespace failurespot {

ModeDiscovery discoverModes(const RolloutDataset &dataset, const ModeDiscoveryInput &input)
{
    ModeDiscovery d;
    std::vector<ModeFeatures> features;
    std::vector<QString> tags;
    for (int i = 0; i < dataset.size(); ++i) {
        if (!input.deviated[size_t(i)])
            continue;
        if (input.actions) {
            features.push_back(modeFeatures((*input.actions)[size_t(i)], (*input.signals)[size_t(i)], input.onset[size_t(i)]));
        } else {
            const TrajectoryData data = dataset.loadTrajectory(i);
            features.push_back(modeFeatures(data, (*input.signals)[size_t(i)], input.onset[size_t(i)]));
        }
        d.trajectories.push_back(i);
        tags.push_back(input.tag[size_t(i)]);
        d.tagged += !tags.back().isEmpty();
    }
    d.suggestionByTrajectory.assign(size_t(dataset.size()), QString());
    if (features.empty()) {
        d.purity = d.adjustedRand = std::nan("");
        return d;
    }
    d.clustering = clusterModes(features, input.seed);
    d.suggestion = suggestModes(d.clustering, tags);
    for (size_t k = 0; k < d.trajectories.size(); ++k)
        d.suggestionByTrajectory[size_t(d.trajectories[k])] = d.suggestion[k];
    // Agreement with the tags over the tagged members only.
    std::vector<int> assignment;
    std::vector<QString> truth;
    for (size_t k = 0; k < tags.size(); ++k)
        if (!tags[k].isEmpty()) {
            assignment.push_back(d.clustering.assignment[k]);
            truth.push_back(tags[k]);
        }
    d.purity = truth.empty() ? std::nan("") : clusterPurity(assignment, truth);
    d.adjustedRand = truth.empty() ? std::nan("") : adjustedRandIndex(assignment, truth);
    return d;
}

} // namespace failurespot
