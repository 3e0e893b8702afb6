#include "transfertaskremoval.h"

#include "experiment/transferinputs.h"

namespace failurespot {

TaskProjection fitEarlyWindowProjection(const DatasetArrays &data, const std::vector<int> &train)
{
    const RowMatrixXf &rows = data.features.rows;
    std::vector<int> offsets{0}, tasks;
    for (int i : train) {
        offsets.push_back(offsets.back() + earlyWindowRows(data, i));
        tasks.push_back(data.task[size_t(i)]);
    }
    RowMatrixXf early(offsets.back(), rows.cols());
    for (size_t k = 0; k < train.size(); ++k)
        early.middleRows(offsets[k], offsets[k + 1] - offsets[k]) =
            rows.middleRows(data.features.offsets[size_t(train[k])], offsets[k + 1] - offsets[k]);
    return TaskProjection::fit(early, offsets, tasks, TaskProjection::Options());
}

FitAndScore taskProjectedCandidate(const DatasetArrays &data, const ExperimentOptions &options)
{
    return [&data, &options](const std::vector<int> &train) -> Scorer {
        const RowMatrixXf &rows = data.features.rows;
        const TaskProjection projection = fitEarlyWindowProjection(data, train);
        // Only the training trajectories' rows are projected for the head (the others are unused).
        RowMatrixXf inputs = rows;
        for (int i : train)
            projection.applyTo(inputs.middleRows(data.features.offsets[size_t(i)], data.rows(i)));
        const Detector d = trainOutcomeHead(inputs, data, train, HeadConfig(), options, 47);
        return [&data, &rows, projection, d](const std::vector<int> &scored) {
            TrajectoryScores s;
            for (int i : scored) {
                RowMatrixXf block = rows.middleRows(data.features.offsets[size_t(i)], data.rows(i));
                projection.applyTo(block);
                s[i] = d.probabilities(block);
            }
            return s;
        };
    };
}

MethodOutput runTaskProjectedHead(const DatasetArrays &data, const ExperimentSplit &split, const ExperimentOptions &options)
{
    QElapsedTimer started;
    started.start();
    return transferOutput(taskProjectedCandidate(data, options), data, split,
                          QStringLiteral("z-scored by the training rows, up to %1 task-predictive directions projected out (INLP); %2")
                              .arg(TaskProjection::Options().directionLimit(int(data.features.rows.cols())))
                              .arg(HeadConfig().describe()),
                          started);
}

} // namespace failurespot
