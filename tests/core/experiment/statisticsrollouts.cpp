#include "statisticsrollouts.h"

#include "data/rolloutwriter.h"

#include <cmath>

using namespace failurespot;

namespace statisticsrollouts {

QString write(const QString &path, int tasks, int rollouts, const std::function<bool(int, int)> &failed, bool signals)
{
    DatasetInfo info;
    info.policy = QStringLiteral("statistics");
    info.chunkSize = 10;
    info.execSteps = 5;
    RolloutWriter writer(path, info);
    const int F = 6;
    for (int task = 0; task < tasks; ++task)
        for (int r = 0; r < rollouts; ++r) {
            const bool bad = failed(task, r);
            const int T = bad ? 9 : 6 + r % 2;
            TrajectoryInfo t;
            t.key = QStringLiteral("task%1_demo_%2").arg(task).arg(r);
            t.taskId = task;
            t.task = QStringLiteral("task %1").arg(task);
            t.success = !bad;
            t.hasSuccess = true;
            t.numSamples = T;
            TrajectoryData d;
            d.features.resize(T, F);
            for (int k = 0; k < T; ++k) {
                d.envStep.push_back(k);
                for (int c = 0; c < F; ++c)
                    d.features(k, c) = std::sin(0.7f * float(k + c + r) + float(task)) + (bad ? 0.2f * float(k) : 0.0f);
            }
            for (size_t s = 0; signals && s < std::size(kSignals); ++s) {
                Eigen::VectorXf v(T);
                for (int k = 0; k < T; ++k)
                    v[k] = 0.1f * float(s + 1) * float(k) * (bad ? 2.0f : 1.0f) + 0.01f * float(r);
                d.signals[QLatin1String(kSignals[s])] = v;
            }
            writer.writeTrajectory(t, d);
        }
    writer.finish();
    return path;
}

ExperimentPlan quickPlan(const QStringList &datasets, const QString &outputDir, int seeds)
{
    ExperimentPlan plan;
    plan.datasets = datasets;
    plan.seeds = seeds;
    plan.outputDir = outputDir;
    plan.options.mlpEpochs = 2;
    plan.options.safeMlpEpochs = 2;
    plan.options.lstmEpochs = 1;
    plan.options.fineTuneEpochs = 1;
    plan.options.hidden = 8;
    plan.options.actprobeHidden = 4;
    return plan;
}

} // namespace statisticsrollouts
