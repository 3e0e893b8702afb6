#include "episodesimulator.h"

#include <numeric>

#include "calibratedlatent.h"
#include "featuremap.h"
#include "framerenderer.h"
#include "scriptedpolicy.h"
#include "simrandom.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace failurespot {

namespace {

constexpr double kGolden = 0.6180339887498949;

std::uint64_t policyKey(const QString &name)
{
    std::uint64_t h = 0xcbf29ce484222325ull; // FNV-1a: stable across Qt versions and platforms
    for (const QChar c : name)
        h = (h ^ c.unicode()) * 0x100000001b3ull;
    return h;
}

// Which rollouts fail is stratified over the rollout index (a golden-ratio sequence with a
// seeded start), so 50 rollouts of a task hit the calibrated failure rate to within one
// rollout instead of the binomial +-6 points; the rest of the rollout stays random.
double outcomeQuantile(const EpisodeRequest &r)
{
    const std::uint64_t base = SimRandom::mix(SimRandom::mix(r.seed, policyKey(r.policy.name)), std::uint64_t(r.task->id) + 1);
    const double start = SimRandom(base).uniform();
    const double q = start + kGolden * double(r.rollout);
    return q - std::floor(q);
}

FailureMode pickMode(const PolicyProfile &policy, SimRandom &rng)
{
    double u = rng.uniform() * (policy.modeMix[0] + policy.modeMix[1] + policy.modeMix[2] + policy.modeMix[3]);
    for (int i = 0; i < 4; ++i) {
        if (u < policy.modeMix[size_t(i)])
            return FailureMode(i + 1);
        u -= policy.modeMix[size_t(i)];
    }
    return FailureMode::Drop;
}

// The injected deviation, its trigger and the bookkeeping for the ground truth.
struct Injection
{
    FailureMode mode = FailureMode::None;
    bool recovers = false;
    int stage = 0, phase = 0, delay = 0, duration = 0, retries = 0;
    bool armed = false, fired = false, overriding = false, recovered = false;
    int overrideQueries = 0;  // remaining queries of a recovering stagnation/swing
    int tDev = -1, tRec = -1;
    int noticeIn = -1;        // steps until a recovering policy notices a dropped object
    double sensitivity = 1.0; // how much of the deviation reaches the representation
    int dipAt = -1;           // a transient confidence dip (successes too), query index
    double dipDepth = 0.0;
};

struct Episode
{
    const EpisodeRequest &req;
    SimRandom rng;
    SimRandom latentNoise; // separate, so leaving features out does not change the rollout
    SimRandom chunkNoise;  // the calibrated model's extra chunk noise, separate for the same reason
    TabletopEnv env;
    PlanState plan;
    Injection inj;
    std::optional<CalibratedLatent> calibrated; // the V2 feature model's own state
    std::vector<Action7> executed;
    double lastGripper = -1.0;

    Episode(const EpisodeRequest &r, std::uint64_t seed)
        : req(r), rng(seed), latentNoise(seed ^ 0x6c6174656e74ull), chunkNoise(seed ^ 0x63686e6bull), env(TabletopEnv::start(*r.task)) {}

    DeviationState deviation() const
    {
        return {inj.tDev, inj.tRec, inj.sensitivity, inj.dipAt, inj.dipDepth};
    }

    std::vector<Action7> healthyChunk(int t, int horizon)
    {
        std::vector<Action7> chunk = ScriptedPolicy::predict(env, plan, horizon);
        // Small noise: a bias shared by the chunk plus independent jitter per action.
        const Eigen::Vector3d bias(rng.normal(), rng.normal(), rng.normal());
        for (Action7 &a : chunk) {
            for (int i = 0; i < 3; ++i)
                a[i] += 0.0005 * bias[i] + 0.0003 * rng.normal();
            for (int i = 3; i < 6; ++i)
                a[i] += 0.002 * rng.normal();
        }
        if (calibrated)
            addDoubtNoise(chunk, calibrated->actionNoiseScale(t, deviation()) - 1.0);
        return chunk;
    }

    // Under the calibrated model a doubting policy samples noisier chunks: more of the same
    // noise on the actions it predicts but does not execute (h >= K), from a stream of its own,
    // so the executed actions, and with them the whole rollout, stay V1's.
    void addDoubtNoise(std::vector<Action7> &chunk, double extra)
    {
        const Eigen::Vector3d bias(chunkNoise.normal(), chunkNoise.normal(), chunkNoise.normal());
        for (size_t h = size_t(req.policy.execSteps); h < chunk.size(); ++h) {
            Action7 &a = chunk[h];
            for (int i = 0; i < 3; ++i)
                a[i] += extra * (0.0005 * bias[i] + 0.0003 * chunkNoise.normal());
            for (int i = 3; i < 6; ++i)
                a[i] += extra * 0.002 * chunkNoise.normal();
        }
    }

    std::vector<Action7> overrideChunk(int horizon)
    {
        std::vector<Action7> chunk(size_t(horizon), Action7::Zero());
        if (inj.mode == FailureMode::Stagnation) {
            for (Action7 &a : chunk) {
                for (int i = 0; i < 6; ++i)
                    a[i] = (i < 3 ? 0.0004 : 0.001) * rng.normal();
                a[6] = lastGripper;
            }
            return chunk;
        }
        // Swinging: a large oscillation whose direction and phase change from chunk to chunk.
        Eigen::Vector3d dir(rng.normal(), rng.normal(), 0.4 * rng.normal());
        dir.normalize();
        const double amplitude = rng.uniform(0.025, 0.045), period = rng.uniform(8, 16), phi = rng.uniform(0, 6.283);
        for (int h = 0; h < horizon; ++h) {
            const double s = std::sin(6.283185 * h / period + phi);
            Action7 &a = chunk[size_t(h)];
            for (int i = 0; i < 3; ++i)
                a[i] = amplitude * (s * dir[i] + 0.3 * rng.normal());
            for (int i = 3; i < 6; ++i)
                a[i] = 0.15 * s * rng.normal();
            a[6] = lastGripper;
        }
        return chunk;
    }

    // Called after every executed env step in query t.
    void afterStep(int t)
    {
        if (inj.mode == FailureMode::None)
            return;
        const int object = req.task->stages[size_t(inj.stage)].object;
        if (!inj.armed && !inj.fired && plan.stage == inj.stage && plan.phase == inj.phase)
            inj.armed = true;
        if (inj.armed && !inj.fired && --inj.delay < 0) {
            inj.fired = true;
            if (inj.mode == FailureMode::RepeatedGrasp) {
                const double angle = rng.uniform(0, 6.283);
                plan.graspOffset = 0.035 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
            } else if (inj.mode == FailureMode::Drop) {
                env.release();
                inj.tDev = t;
                inj.noticeIn = inj.recovers ? rng.integer(8, 16) : -1;
            } else {
                inj.overriding = true; // from the next query on
                inj.overrideQueries = inj.recovers ? (inj.duration + req.policy.execSteps - 1) / req.policy.execSteps : 1 << 30;
            }
        }
        if (inj.mode == FailureMode::RepeatedGrasp && inj.fired) {
            if (inj.tDev < 0 && plan.failedGrasps > 0)
                inj.tDev = t;
            if (inj.recovers && plan.failedGrasps >= inj.retries)
                plan.graspOffset.setZero();
        }
        if (inj.mode == FailureMode::Drop && inj.noticeIn >= 0 && --inj.noticeIn < 0) {
            plan.stage = inj.stage; // the policy notices and goes back for the object
            plan.phase = 0;
            plan.done = false;
        }
        if ((inj.mode == FailureMode::RepeatedGrasp || inj.mode == FailureMode::Drop) && inj.recovers
            && inj.tDev >= 0 && inj.tRec < 0 && env.held == object && !inj.recovered) {
            inj.recovered = true;
            inj.tRec = t + 1;
        }
    }

    // Stage, phase, done, end-effector position, gripper opening, held: what the policy sees.
    Eigen::VectorXf situation() const
    {
        const double stages = double(req.task->stages.size());
        Eigen::VectorXf s(8);
        s << float(plan.stage / stages), float(plan.phase / 8.0), float(plan.done ? 1.0 : 0.0), float(3.0 * env.ee[0]),
            float(3.0 * env.ee[1]), float(3.0 * env.ee[2]), float(env.opening), env.held >= 0 ? 1.0f : 0.0f;
        return s;
    }

    Eigen::VectorXf latent(int t, const Eigen::VectorXf &taskEmbedding)
    {
        if (calibrated)
            return calibrated->latent(t, deviation(), situation(), *req.features, req.task->id);
        // The policy's confidence falls gradually once it has deviated, and comes back after
        // a recovery; before t_dev it is the same as in a successful rollout.
        // How strongly the representation reflects a deviation varies by rollout (some failures
        // barely show in h_t), and successes have confidence dips of their own, so the signal
        // is real but not trivially separable.
        double confidence = 1.0;
        const double k = req.policy.execSteps;
        if (inj.tDev >= 0 && t > inj.tDev) {
            const double floor = 1.0 - 0.75 * inj.sensitivity;
            confidence = floor + (1.0 - floor) * std::exp(-(t - inj.tDev) * k / 60.0);
            if (inj.tRec >= 0 && t >= inj.tRec)
                confidence = 1.0 - (1.0 - confidence) * std::exp(-(t - inj.tRec + 1) * k / 20.0);
        }
        if (inj.dipAt >= 0 && t >= inj.dipAt)
            confidence -= inj.dipDepth * std::exp(-double(t - inj.dipAt) * k / 25.0);
        confidence += 0.08 * latentNoise.normal();
        Eigen::VectorXf z(FeatureMap::kLatentDim);
        z.head(FeatureMap::kTaskEmbeddingDim) = taskEmbedding;
        int i = FeatureMap::kTaskEmbeddingDim;
        const Eigen::VectorXf s = situation();
        z.segment(i, s.size()) = s;
        i += int(s.size());
        z[i++] = float(1.2 * (2.0 * confidence - 1.0));
        z[i++] = float(-0.9 * (2.0 * confidence - 1.0));
        z[i++] = float(0.6 * confidence * confidence);
        while (i < FeatureMap::kLatentDim)
            z[i++] = float(0.3 * latentNoise.normal());
        return z;
    }
};

} // namespace

SimulatedRollout EpisodeSimulator::simulate(const EpisodeRequest &req)
{
    const std::uint64_t seed = SimRandom::mix(SimRandom::mix(SimRandom::mix(req.seed, policyKey(req.policy.name)),
                                                             std::uint64_t(req.task->id) + 101),
                                              std::uint64_t(req.rollout) + 7);
    Episode ep(req, seed);
    SimulatedRollout out;
    const double pFail = req.policy.failureProbability(req.task->difficulty);
    const double u = outcomeQuantile(req);
    Injection &inj = ep.inj;
    if (u < pFail + (1.0 - pFail) * req.policy.recoveredShare) {
        inj.mode = pickMode(req.policy, ep.rng);
        inj.recovers = u >= pFail;
        std::vector<int> stages;
        for (size_t s = 0; s < req.task->stages.size(); ++s)
            if (inj.mode != FailureMode::Drop || !req.task->objects[size_t(req.task->stages[s].object)].handle)
                stages.push_back(int(s));
        // Real policies mostly go wrong after some progress: later stages are twice as likely.
        std::vector<double> weights;
        for (size_t k = 0; k < stages.size(); ++k)
            weights.push_back(1.0 + double(k));
        double pick = ep.rng.uniform(0.0, std::accumulate(weights.begin(), weights.end(), 0.0));
        size_t chosen = 0;
        while (chosen + 1 < stages.size() && pick > weights[chosen])
            pick -= weights[chosen++];
        inj.stage = stages[chosen];
        // Pauses and swings start before the object is lifted: later, a short carry (a stove
        // knob) could finish the task before the deviation shows, and the rollout would succeed.
        inj.phase = inj.mode == FailureMode::Drop ? 4 : inj.mode == FailureMode::RepeatedGrasp ? 0 : ep.rng.integer(1, 2);
        inj.delay = inj.mode == FailureMode::Drop ? ep.rng.integer(2, 5) : inj.mode == FailureMode::RepeatedGrasp ? 0 : ep.rng.integer(2, 8);
        inj.duration = inj.mode == FailureMode::Stagnation ? ep.rng.integer(40, 90) : ep.rng.integer(25, 60);
        inj.retries = ep.rng.integer(1, 2);
    }
    // Drawn from the latent stream so the representation model never changes the dynamics.
    inj.sensitivity = ep.latentNoise.uniform(0.25, 1.0);
    if (ep.latentNoise.uniform(0.0, 1.0) < 0.35) {
        inj.dipAt = ep.latentNoise.integer(10, 200) / req.policy.execSteps;
        inj.dipDepth = ep.latentNoise.uniform(0.2, 0.5);
    }
    out.mode = inj.mode;
    out.plannedSuccess = inj.mode == FailureMode::None || inj.recovers;
    if (req.featureModel == FeatureModel::V2) // drawn after V1's, so V1 files never change
        ep.calibrated.emplace(ep.latentNoise, !out.plannedSuccess, req.policy.execSteps);

    const int H = req.policy.chunkSize, K = req.policy.execSteps, D = 7;
    const Eigen::VectorXf taskEmbedding = req.features ? req.features->taskEmbedding(req.task->id) : Eigen::VectorXf();
    std::vector<std::vector<Action7>> chunks;
    std::vector<Eigen::VectorXf> features;
    std::vector<FrameRenderer> renderers;
    for (const SimCamera camera : req.cameras)
        renderers.emplace_back(req.frameSize, camera);
    if (renderers.size() > 1)
        out.moreFrames.resize(renderers.size() - 1);
    const size_t frameBytes = size_t(req.frameSize) * size_t(req.frameSize) * 3;
    bool success = false;
    int n = 0;
    for (int t = 0; n < req.stepLimit && !success; ++t) {
        out.data.envStep.push_back(n);
        if (req.features)
            features.push_back(req.features->apply(ep.latent(t, taskEmbedding)));
        bool overriding = false;
        if (inj.overriding) {
            if (inj.tDev < 0) {
                inj.tDev = t;
                out.overrideBegin = t;
            }
            if (inj.overrideQueries-- > 0) {
                overriding = true;
            } else {
                inj.overriding = false;
                out.overrideEnd = t;
                // Back on track once the arm has settled after a swing; at once after a pause.
                inj.tRec = inj.mode == FailureMode::Swinging ? t + (10 + K - 1) / K : t;
            }
        }
        chunks.push_back(overriding ? ep.overrideChunk(H) : ep.healthyChunk(t, H));
        for (int k = 0; k < K && n < req.stepLimit && !success; ++k, ++n) {
            for (size_t c = 0; req.frameSize > 0 && c < renderers.size(); ++c) {
                std::vector<std::uint8_t> &frames = c == 0 ? out.frames : out.moreFrames[c - 1];
                frames.resize(frames.size() + frameBytes);
                renderers[c].render(ep.env, frames.data() + frames.size() - frameBytes);
            }
            const Action7 &a = chunks.back()[size_t(k)];
            if (!overriding)
                ScriptedPolicy::control(ep.env, ep.plan); // keeps the plan in step with the world
            ep.env.step(a);
            ep.lastGripper = a[6] > 0 ? 1.0 : -1.0;
            ep.executed.push_back(a);
            ep.afterStep(t);
            success = ep.env.success();
        }
    }
    if (inj.overriding && out.overrideBegin >= 0 && out.overrideEnd < 0)
        out.overrideEnd = int(chunks.size());

    const int T = int(chunks.size()), N = n;
    TrajectoryData &d = out.data;
    d.chunkSize = H;
    d.actionDim = D;
    d.actions.resize(N, D);
    for (int r = 0; r < N; ++r)
        d.actions.row(r) = ep.executed[size_t(r)].cast<float>().transpose();
    d.chunks.resize(T, H * D);
    for (int t = 0; t < T; ++t)
        for (int h = 0; h < H; ++h)
            d.chunks.block(t, h * D, 1, D) = chunks[size_t(t)][size_t(h)].cast<float>().transpose();
    if (req.features) {
        d.features.resize(T, req.features->featureDim());
        SimRandom noise(seed ^ 0x6e6f697365ull);
        for (int t = 0; t < T; ++t)
            for (int f = 0; f < d.features.cols(); ++f)
                d.features(t, f) = features[size_t(t)][f] + float(0.02 * noise.normal());
    }

    TrajectoryInfo &info = out.info;
    info.taskId = req.task->id;
    info.task = req.task->instruction;
    info.numSamples = N;
    info.numTimestamps = T;
    info.success = success;
    info.hasSuccess = true;
    info.hasGroundTruth = true;
    info.gtTDev = inj.tDev;
    info.gtTRec = success && inj.tDev >= 0 && inj.tRec > inj.tDev ? std::min(inj.tRec, T) : -1;
    if (success && inj.tDev >= 0 && info.gtTRec < 0)
        info.gtTRec = std::min(inj.tDev + 1, T); // a deviation that resolved itself at once
    info.gtMode = inj.tDev >= 0 ? failureModeName(out.mode) : failureModeName(FailureMode::None);
    info.hasFeatures = req.features != nullptr;
    info.hasChunks = true;
    info.hasActions = true;
    if (req.frameSize > 0 && !req.cameras.empty()) {
        info.frameSource = FrameSource::InFile;
        info.frameWidth = info.frameHeight = req.frameSize;
        out.frameSize = req.frameSize;
        for (const SimCamera camera : req.cameras) {
            const QString name = FrameRenderer::cameraName(camera);
            const QString location = QStringLiteral("obs/%1_rgb").arg(name);
            info.cameras.push_back({name, FrameSource::InFile, location, req.frameSize, req.frameSize, location});
        }
        info.frameLocation = info.cameras.front().location;
    }
    return out;
}

} // namespace failurespot
