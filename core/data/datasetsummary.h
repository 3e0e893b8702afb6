#pragma once

#include "rolloutdataset.h"

#include <QJsonObject>
#include <QString>

namespace failurespot {

// What `failurespot-cli inspect` and the workbench's dataset panel show about a file: counts,
// tasks, outcomes, lengths and what each trajectory carries. Built from metadata only.
struct DatasetSummary
{
    struct TaskRow
    {
        int taskId = -1;
        QString task;
        int trajectories = 0;
        int successes = 0;
    };
    struct LengthStats
    {
        int min = 0, median = 0, max = 0;
        double mean = 0.0;
    };

    DatasetInfo info;
    int trajectories = 0;
    int withOutcome = 0;
    int successes = 0;
    int withFeatures = 0, withChunks = 0, withActions = 0, withFramesInFile = 0, withVideo = 0;
    int withGroundTruth = 0, withProblems = 0;
    LengthStats envSteps, timestamps;
    std::vector<TaskRow> tasks;

    double successRate() const { return withOutcome ? double(successes) / withOutcome : 0.0; }
};

DatasetSummary summarize(const RolloutDataset &dataset);

QJsonObject summaryToJson(const DatasetSummary &summary, const RolloutDataset &dataset);
QString summaryToText(const DatasetSummary &summary, const RolloutDataset &dataset,
                      int maxTrajectories = 20);

} // namespace failurespot
