#pragma once

#include <QString>

#include <vector>

namespace failurespot {

class RolloutDataset;

// Who does what in the workbench's loop. The queue offers only `pool` trajectories; a quarter
// of the dataset is held out and never trained on: its `validation` half picks the best epoch
// (and is the live metric while training), its `evaluation` half gives the reported AUROCs
// and, through its successes, calibrates the conformal band. Assignment is by a hash of each
// trajectory's key within its recorded outcome, so it is stable across sessions and machines.
struct WorkbenchSplit
{
    std::vector<int> pool, validation, evaluation; // dataset indices, ascending
};
WorkbenchSplit makeWorkbenchSplit(const RolloutDataset &dataset, double heldOutFraction = 0.25);

// One human label in the form the method trains on (dataset index; a recovered success has
// failed = false with both times; a clean success has tDev = -1).
struct HumanLabel
{
    int trajectory = -1;
    bool failed = false;
    int tDev = -1;
    int tRec = -1;
    QString mode;   // failure mode tag, "" = none
};

} // namespace failurespot
