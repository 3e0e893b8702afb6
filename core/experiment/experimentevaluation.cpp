#include "experimentevaluation.h"

#include <algorithm>

namespace failurespot {

std::vector<EvaluatedTrajectory> evaluatedTrajectories(const DatasetArrays &data, const std::vector<int> &ids,
                                                       const std::map<int, Eigen::VectorXf> &scores)
{
    std::vector<EvaluatedTrajectory> v;
    for (int i : ids) {
        EvaluatedTrajectory t;
        t.key = data.dataset->trajectory(i).key;
        t.task = data.task[size_t(i)];
        t.failed = data.failed[size_t(i)];
        t.tDev = data.tDev[size_t(i)];
        t.scores = scores.at(i);
        t.labels = data.hasTimestampLabels ? Eigen::VectorXf(data.groundTruth.segment(data.features.offsets[size_t(i)], data.rows(i)))
                                           : Eigen::VectorXf::Constant(data.rows(i), float(t.failed));
        v.push_back(std::move(t));
    }
    return v;
}

std::vector<ConformalBand> seenSuccessBands(const DatasetArrays &data, const ExperimentSplit &split,
                                            const std::map<int, Eigen::VectorXf> &scores, const std::vector<double> &alphas)
{
    std::vector<Eigen::VectorXf> calibration;
    int longest = 0;
    for (const auto &[i, p] : scores)
        longest = std::max(longest, int(p.size()));
    for (int i : split.seenEval)
        if (!data.failed[size_t(i)])
            calibration.push_back(scores.at(i));
    std::vector<ConformalBand> bands;
    if (calibration.size() >= 4)
        for (double a : alphas)
            bands.push_back(calibrateBand(calibration, a, BandQuantile::Linear, 0, longest));
    return bands;
}

} // namespace failurespot
