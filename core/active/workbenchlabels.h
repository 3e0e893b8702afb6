#pragma once

#include "active/workbenchsplit.h"
#include "model/experimentdata.h"
#include "model/trainer.h"

#include <map>
#include <vector>

namespace failurespot {

// The workbench's labels in the form the jobs read them: the human label of a trajectory when
// there is one, else the file's ground truth (when the file has it).
struct WorkbenchLabels
{
    std::map<int, HumanLabel> human; // dataset index -> label

    explicit WorkbenchLabels(const std::vector<HumanLabel> &labels = {});

    bool known(const ExperimentData &d, int i) const;
    bool failed(const ExperimentData &d, int i) const;
    int tDev(const ExperimentData &d, int i) const;
    Eigen::VectorXf labels(const ExperimentData &d, int i) const;
};

// A TrainingSet over every trajectory of `d` with nothing labeled yet.
TrainingSet emptyTrainingSet(const ExperimentData &d);

// Marks `which` (dataset indices) labeled where their labels are known, with those labels.
void setLabels(TrainingSet &set, const ExperimentData &d, const WorkbenchLabels &labels, const std::vector<int> &which);

} // namespace failurespot
