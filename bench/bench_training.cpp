// Detector training and monitor benchmarks (issue: detectors). Prints, per configuration, the
// median time per training epoch over `repeats` epochs on synthetic data of about 40,000
// timesteps, the achieved GFLOP/s, the online monitor's median step time, and the peak memory
// of training relative to the feature matrix. bench/torch_training.py runs the same work in
// PyTorch; scripts/bench runs both and compares.
#include "benchutil.h"

#include "model/onlinemonitor.h"
#include "model/trainer.h"

#include <Eigen/Core>

#include <cstring>
#include <random>
#include <string>
#include <sys/resource.h>

using namespace failurespot;

namespace {

struct Data
{
    RowMatrixXf features;
    TrainingSet set;
};

Data makeData(int trajectories, int length, int F)
{
    Data d;
    std::mt19937 rng(1);
    std::normal_distribution<float> normal;
    d.features.resize(Eigen::Index(trajectories) * length, F);
    for (Eigen::Index i = 0; i < d.features.size(); ++i)
        d.features.data()[i] = normal(rng);
    d.set.offsets.push_back(0);
    d.set.targets.resize(d.features.rows());
    for (int i = 0; i < trajectories; ++i) {
        d.set.offsets.push_back(d.set.offsets.back() + length);
        d.set.failed.push_back(i % 2);
        d.set.labeled.push_back(1);
        for (int t = 0; t < length; ++t)
            d.set.targets[i * length + t] = (i % 2) && t > length / 2 ? 1.0f : 0.0f;
    }
    d.set.features = &d.features;
    return d;
}

double epochFlops(DetectorKind kind, double rows, double F, double H)
{
    // forward + two backward products per weight matrix: 3 x 2 x rows x (weights)
    return kind == DetectorKind::Mlp ? 6.0 * rows * (F * H + H) : 6.0 * rows * (F * 4 * H + H * 4 * H + H);
}

} // namespace

int main(int argc, char *argv[])
{
    const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    Eigen::setNbThreads(threads);
    std::printf("threads=%d eigen_threads=%d simd=%s\n", threads, Eigen::nbThreads(), Eigen::SimdInstructionSetsInUse());
    for (int F : {256, 2048}) {
        Data data = makeData(200, 200, F); // 40,000 timesteps
        for (DetectorKind kind : {DetectorKind::Mlp, DetectorKind::Lstm}) {
            DetectorConfig config;
            config.kind = kind;
            TrainingOptions options;
            options.epochs = 1;
            options.batchRows = 512;
            options.batchTrajectories = 16;
            options.standardize = false;
            const Detector *previous = nullptr;
            TrainingResult last;
            const double ms = medianMs(repeats, [&](int) {
                last = trainDetector(config, LabelSource::Timestamp, data.set, nullptr, options, {}, previous);
            });
            const double gflops = epochFlops(kind, double(data.features.rows()), F, 256) / (ms * 1e6);
            std::printf("train %s F=%d epoch_ms median=%.1f gflops=%.1f\n", qPrintable(detectorKindName(kind)), F, ms, gflops);

            OnlineMonitor monitor(last.detector);
            const double stepUs = 1000.0 * medianMs(2001, [&](int r) { monitor.step(data.features.row(r % 1000)); });
            std::printf("monitor %s F=%d step_us median=%.1f\n", qPrintable(detectorKindName(kind)), F, stepUs);
            std::fflush(stdout);
        }
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double featureMb = 40000.0 * 2048 * 4 / 1e6;
    std::printf("memory peak_rss_mb=%.0f largest_feature_matrix_mb=%.0f ratio=%.2f\n", usage.ru_maxrss / 1024.0, featureMb,
                usage.ru_maxrss / 1024.0 / featureMb);
    return 0;
}
