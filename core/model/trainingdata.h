#pragma once

#include "trainer.h"

#include "data/progress.h"
#include "data/rolloutdataset.h"
#include "data/timesteplabels.h" // timestepLabels, which moved down a layer

#include <vector>

namespace failurespot {

// The features of chosen trajectories stacked into one matrix, loaded one trajectory at a time
// so peak memory stays near the size of the result.
struct StackedFeatures
{
    RowMatrixXf rows;
    std::vector<int> offsets;      // trajectories + 1
    std::vector<int> trajectories; // dataset indices, in stacking order

    auto trajectory(int k) const
    {
        return rows.middleRows(offsets[size_t(k)], offsets[size_t(k) + 1] - offsets[size_t(k)]);
    }
};

StackedFeatures stackFeatures(const RolloutDataset &dataset, const std::vector<int> &indices,
                              const ProgressCallback &progress = {});

// A TrainingSet over `stacked` with every trajectory labeled and targets zero; callers fill
// targets for their label source.
TrainingSet makeTrainingSet(const StackedFeatures &stacked, const RolloutDataset &dataset);

} // namespace failurespot
