// The C++ side of the Python module's benchmark (bench/bench_python.py is the other): the
// online monitor's median step time for each detector file on the rollout file's first
// trajectory's features, and the median time to read that trajectory's features. For a
// task-normalised detector (the recommended transfer method) also its peer: the same weights
// with the pooled z-scoring instead of the task's statistics, so the ratio is what the
// per-task mapping costs a step; and the time to add one unlabeled rollout to a task. For a
// projected detector (TaskProject-MLP) its peer without the projection (the same weights and
// z-scoring), so the ratio is what projecting out its r directions costs a step.
// Usage: bench_monitor ROLLOUTS.h5 MODEL.fsdet [MODEL.fsdet ...]

#include "benchutil.h"

#include "data/rolloutdataset.h"
#include "model/detector.h"
#include "model/detectorconfig.h"
#include "model/onlinemonitor.h"

#include <QString>

using namespace failurespot;

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_monitor ROLLOUTS.h5 MODEL.fsdet [MODEL.fsdet ...]\n");
        return 2;
    }
    const auto dataset = openRolloutDataset(QString::fromLocal8Bit(argv[1]));
    const double readMs = medianMs(21, [&](int) { (void)dataset->loadTrajectory(0).features.sum(); });
    const TrajectoryData data = dataset->loadTrajectory(0);
    std::printf("read trajectory 0 (T=%d, F=%d) features_ms median=%.3f\n", int(data.features.rows()), int(data.features.cols()), readMs);
    const QString task = taskKey(dataset->trajectory(0).taskId);
    const int T = int(data.features.rows());
    auto stepMedianUs = [&](const Detector &detector, float &sink) {
        OnlineMonitor monitor(detector, task);
        return 1000.0 * medianMs(4001, [&](int r) {
            if (r % T == 0)
                monitor.reset();
            sink += monitor.step(data.features.row(r % T));
        });
    };
    for (int k = 2; k < argc; ++k) {
        const Detector detector = Detector::load(QString::fromLocal8Bit(argv[k]));
        float sink = 0.0f;
        const double stepUs = stepMedianUs(detector, sink);
        std::printf("monitor %s F=%d method=%s step_us median=%.2f (checksum %.3f)\n", qPrintable(detectorKindName(detector.config.kind)),
                    detector.config.inputDim, detector.method.isEmpty() ? "-" : qPrintable(detector.method), stepUs, double(sink));
        if (detector.taskProjection) {
            Detector peer = detector;
            peer.taskProjection.reset();
            const double peerUs = stepMedianUs(peer, sink);
            std::printf("  peer (same weights, no projection) step_us median=%.2f ratio=%.2f; %d directions removed (checksum %.3f)\n",
                        peerUs, stepUs / peerUs, detector.taskProjection->removedDirections(), double(sink));
        }
        if (!detector.taskNormalizer)
            continue;
        Detector peer = detector;
        const TaskStatistics &pooled = detector.taskNormalizer->pooled();
        peer.taskNormalizer.reset();
        peer.scaler.mean = pooled.mean.transpose().cast<float>();
        peer.scaler.inverseStd = (pooled.m2 / double(std::max<long long>(pooled.count - 1, 1))).cwiseSqrt().cwiseMax(1e-6).cwiseInverse().transpose().cast<float>();
        const double peerUs = stepMedianUs(peer, sink);
        OnlineMonitor updating(detector, task);
        const double observeMs = medianMs(21, [&](int) { updating.observeUnlabeled(task, data.features); });
        std::printf("  peer (same weights, pooled z-scoring) step_us median=%.2f ratio=%.2f; observeUnlabeled of one rollout (T=%d) "
                    "ms median=%.3f (checksum %.3f)\n",
                    peerUs, stepUs / peerUs, T, observeMs, double(sink));
    }
    return 0;
}
