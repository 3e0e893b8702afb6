// The C++ side of the Python module's benchmark (bench/bench_python.py is the other): the
// online monitor's median step time for each detector file on the rollout file's first
// trajectory's features, and the median time to read that trajectory's features.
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
    for (int k = 2; k < argc; ++k) {
        const Detector detector = Detector::load(QString::fromLocal8Bit(argv[k]));
        OnlineMonitor monitor(detector);
        const int T = int(data.features.rows());
        float sink = 0.0f;
        const double stepUs = 1000.0 * medianMs(4001, [&](int r) {
            if (r % T == 0)
                monitor.reset();
            sink += monitor.step(data.features.row(r % T));
        });
        std::printf("monitor %s F=%d step_us median=%.2f (checksum %.3f)\n", qPrintable(detectorKindName(detector.config.kind)),
                    detector.config.inputDim, stepUs, double(sink));
    }
    return 0;
}
