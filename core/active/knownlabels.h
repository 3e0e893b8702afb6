#pragma once

#include "model/datasetarrays.h"
#include "model/trainer.h"

#include <QString>

#include <map>
#include <vector>

namespace failurespot {

// One human label in the form the method trains on (dataset index; a recovered success has
// failed = false with both times; a clean success has tDev = -1).
struct HumanLabel
{
    int trajectory = -1;
    bool failed = false;
    int tDev = -1;
    int tRec = -1;
    QString mode;         // failure mode tag, "" = none
    double seconds = 0.0; // what it cost the annotator: recorded, else the cost model's prediction
};

// The workbench's labels in the form the jobs read them: the human label of a trajectory when
// there is one, else the file's ground truth (when the file has it).
struct KnownLabels
{
    std::map<int, HumanLabel> human; // dataset index -> label

    explicit KnownLabels(const std::vector<HumanLabel> &labels = {});

    bool known(const DatasetArrays &d, int i) const;
    bool failed(const DatasetArrays &d, int i) const;
    int tDev(const DatasetArrays &d, int i) const;
    Eigen::VectorXf labels(const DatasetArrays &d, int i) const;
};

// A TrainingSet over every trajectory of `d` with nothing labeled yet.
TrainingSet emptyTrainingSet(const DatasetArrays &d);

} // namespace failurespot
