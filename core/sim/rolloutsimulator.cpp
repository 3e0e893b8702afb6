#include "rolloutsimulator.h"

#include "data/rolloutwriter.h"
#include "featuremap.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

namespace failurespot {

RolloutSimulator::RolloutSimulator(const SimulationOptions &options)
    : m_options(options)
{
    const auto policy = PolicyProfile::byName(options.policy);
    if (!policy)
        throw std::invalid_argument("unknown policy (expected pi0, pi0-fast or openvla)");
    m_policy = *policy;
    if (options.tasks < 1 || options.tasks > int(libero10Tasks().size()))
        throw std::invalid_argument("the number of tasks must be 1 to 10");
    if (options.rolloutsPerTask < 1)
        throw std::invalid_argument("the number of rollouts must be at least 1");
    if (options.featureDim < 0 || options.featureDim > 4096)
        throw std::invalid_argument("the feature dimension must be 0 to 4096");
    if (options.frameSize != 0 && (options.frameSize < 16 || options.frameSize > 256))
        throw std::invalid_argument("the frame size must be 16 to 256");
    if (options.cameras.empty())
        throw std::invalid_argument("at least one camera is needed (use no frames instead)");
    for (size_t i = 0; i < options.cameras.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (options.cameras[i] == options.cameras[j])
                throw std::invalid_argument("a camera is listed twice");
    // The file lists obs/agentview_rgb first whatever order it was written in (the readers'
    // default camera), so the rollouts keep that order too: frames is always the default camera.
    std::sort(m_options.cameras.begin(), m_options.cameras.end());
    if (options.featureDim > 0)
        m_features = std::make_unique<FeatureMap>(options.featureDim, options.featureModel);
    if (m_options.threads <= 0)
        m_options.threads = int(std::max(1u, std::thread::hardware_concurrency()));
}

RolloutSimulator::~RolloutSimulator() = default;

DatasetInfo RolloutSimulator::datasetInfo() const
{
    DatasetInfo info;
    info.policy = m_policy.name;
    info.chunkSize = m_policy.chunkSize;
    info.execSteps = m_policy.execSteps;
    info.actionDim = 7;
    info.featureDim = m_options.featureDim;
    info.envArgs = QStringLiteral("{\"env_name\": \"failurespot-sim-libero10\", \"seed\": %1, \"step_limit\": %2, "
                                  "\"action_space\": \"ee_delta_7d\", \"feature_model\": \"%3\"}")
                       .arg(m_options.seed)
                       .arg(m_options.stepLimit)
                       .arg(featureModelName(m_options.featureModel));
    return info;
}

SimulatedRollout RolloutSimulator::simulate(int index) const
{
    EpisodeRequest request;
    request.policy = m_policy;
    request.task = &libero10Tasks()[size_t(index / m_options.rolloutsPerTask)];
    request.rollout = index % m_options.rolloutsPerTask;
    request.seed = m_options.seed;
    request.stepLimit = m_options.stepLimit;
    request.features = m_features.get();
    request.featureModel = m_options.featureModel;
    request.frameSize = m_options.frameSize;
    request.cameras = m_options.cameras;
    SimulatedRollout rollout = EpisodeSimulator::simulate(request);
    rollout.info.index = index;
    rollout.info.key = QStringLiteral("demo_%1").arg(index);
    return rollout;
}

void RolloutSimulator::run(const std::function<void(SimulatedRollout &&)> &sink, const ProgressCallback &progress) const
{
    const int total = count();
    const QString label = QStringLiteral("simulating %1").arg(m_policy.name);
    if (!reportProgress(progress, 0, total, label))
        throw Cancelled{};
    // Batches keep memory bounded (frames are large) while the workers stay busy.
    const int threads = std::min(m_options.threads, total);
    const int batch = threads * 4;
    for (int first = 0; first < total; first += batch) {
        const int size = std::min(batch, total - first);
        std::vector<SimulatedRollout> results(static_cast<size_t>(size));
        std::atomic<int> next{0};
        const auto work = [&] {
            for (int i = next++; i < size; i = next++)
                results[size_t(i)] = simulate(first + i);
        };
        if (threads == 1) {
            work();
        } else {
            std::vector<std::thread> pool;
            for (int w = 0; w < threads; ++w)
                pool.emplace_back(work);
            for (std::thread &thread : pool)
                thread.join();
        }
        for (int i = 0; i < size; ++i) {
            sink(std::move(results[size_t(i)]));
            if (!reportProgress(progress, first + i + 1, total, label))
                throw Cancelled{};
        }
    }
}

SimulationSummary RolloutSimulator::write(const QString &path, const ProgressCallback &progress) const
{
    RolloutWriter writer(path, datasetInfo());
    SimulationSummary summary;
    run([&](SimulatedRollout &&r) {
            std::vector<CameraFrames> cameras;
            const int n = int(r.data.actions.rows());
            for (size_t c = 0; !r.frames.empty() && c < m_options.cameras.size(); ++c) {
                const std::vector<std::uint8_t> &pixels = c == 0 ? r.frames : r.moreFrames[c - 1];
                cameras.push_back({FrameRenderer::cameraName(m_options.cameras[c]),
                                   FrameBlock{pixels.data(), n, r.frameSize, r.frameSize}});
            }
            writer.writeTrajectory(r.info, r.data, cameras);
            ++summary.written;
            summary.successes += r.info.success ? 1 : 0;
            summary.modes.push_back(r.mode);
        },
        progress);
    writer.finish();
    return summary;
}

} // namespace failurespot
