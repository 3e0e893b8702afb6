#pragma once

#include "data/rolloutdataset.h"

#include <utility>
#include <vector>

namespace failurespot {

// A rollout file held in memory: features, outcome, task and optionally a chunk_mse signal per
// trajectory, so the realism statistics can be checked on data whose values are known by
// construction. H = 50, K = 5 as pi0 (overlapping chunks).
class MemoryDataset : public RolloutDataset
{
public:
    explicit MemoryDataset(const QString &path = QStringLiteral("memory.h5"))
    {
        m_info.path = path;
        m_info.format = QStringLiteral("failurespot-rollouts");
        m_info.chunkSize = 50;
        m_info.execSteps = 5;
    }

    // An empty chunkMse leaves the trajectory without any action signal.
    void add(int task, bool failed, const RowMatrixXf &features, const Eigen::VectorXf &chunkMse = {})
    {
        TrajectoryInfo t;
        t.index = size();
        t.key = QStringLiteral("demo_%1").arg(t.index);
        t.taskId = task;
        t.success = !failed;
        t.hasSuccess = true;
        t.hasFeatures = true;
        t.numSamples = t.numTimestamps = int(features.rows());
        TrajectoryData d;
        d.features = features;
        for (int k = 0; k < t.numTimestamps; ++k)
            d.envStep.push_back(k);
        if (chunkMse.size() > 0) {
            d.signals[QStringLiteral("chunk_mse")] = chunkMse;
            d.signals[QStringLiteral("action_norm")] = Eigen::VectorXf::Ones(chunkMse.size());
            if (!m_info.signalNames.contains(QLatin1String("chunk_mse")))
                m_info.signalNames << QStringLiteral("chunk_mse") << QStringLiteral("action_norm");
        }
        m_info.featureDim = int(features.cols());
        m_trajectories.push_back(t);
        m_data.push_back(std::move(d));
    }

    TrajectoryInfo &info(int index) { return m_trajectories[size_t(index)]; }

    TrajectoryData loadTrajectory(int index) const override { return m_data[size_t(index)]; }

protected:
    cv::Mat readFrame(int, int) const override { return {}; }

private:
    std::vector<TrajectoryData> m_data;
};

} // namespace failurespot
