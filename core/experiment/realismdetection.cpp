#include "realismdetection.h"
#include "data/notanumber.h"

#include "eval/auroc.h"
#include "experiment/experimentsplit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace failurespot {

namespace {


int taskMinStep(const DatasetArrays &data, int trajectory)
{
    const auto it = data.taskMinSteps.find(data.task[size_t(trajectory)]);
    return it == data.taskMinSteps.end() ? data.rows(trajectory) : it->second;
}

double windowMax(const Eigen::VectorXf &scores, int window)
{
    const Eigen::Index n = std::min<Eigen::Index>(scores.size(), window);
    return n > 0 ? double(scores.head(n).maxCoeff()) : -std::numeric_limits<double>::infinity();
}

} // namespace

int SeededValue::defined() const
{
    return int(std::count_if(perSeed.begin(), perSeed.end(), [](double v) { return !std::isnan(v); }));
}

double SeededValue::mean() const
{
    double sum = 0.0;
    for (double v : perSeed)
        if (!std::isnan(v))
            sum += v;
    const int n = defined();
    return n > 0 ? sum / n : kNaN;
}

const std::array<double, 4> &earlyFractions()
{
    static const std::array<double, 4> q = {0.1, 0.25, 0.5, 1.0};
    return q;
}

int earlyWindow(double q, int taskMinStep)
{
    return std::max(1, int(std::ceil(q * double(taskMinStep))));
}

double earlyTrajectoryAuroc(const std::map<int, Eigen::VectorXf> &scores, const std::vector<int> &evaluated,
                            const DatasetArrays &data, double q)
{
    std::vector<double> s;
    std::vector<int> y;
    for (int i : evaluated) {
        s.push_back(windowMax(scores.at(i), earlyWindow(q, taskMinStep(data, i))));
        y.push_back(data.failed[size_t(i)]);
    }
    return auroc(s, y);
}

EarlyPredictability earlyPredictability(const DatasetArrays &data, int seeds, const ExperimentOptions &options,
                                        const ProgressCallback &progress)
{
    EarlyPredictability e;
    if (seeds < 1) {
        e.reason = QStringLiteral("not computed (no SAFE-MLP seeds asked for)");
        return e;
    }
    const RolloutDataset &dataset = *data.dataset;
    const size_t atOne = earlyFractions().size() - 1;
    for (int seed = 0; seed < seeds; ++seed) {
        if (!reportProgress(progress, seed, seeds, QStringLiteral("training SAFE-MLP")))
            throw Cancelled{};
        const ExperimentSplit split = makeExperimentSplit(dataset, unsigned(seed));
        e.singleTask = split.singleTask;
        ExperimentOptions o = options;
        o.seed = unsigned(seed);
        const MethodOutput out = runMethod(QStringLiteral("SAFE-MLP"), data, split, o);
        if (options.cancel && options.cancel->load())
            throw Cancelled{}; // training stops early but returns: its scores are not a result
        for (size_t k = 0; k < earlyFractions().size(); ++k) {
            e.seen[k].perSeed.push_back(earlyTrajectoryAuroc(out.scores, split.seenEval, data, earlyFractions()[k]));
            if (!split.singleTask)
                e.unseen[k].perSeed.push_back(earlyTrajectoryAuroc(out.scores, split.unseenEval, data, earlyFractions()[k]));
        }
        if (!split.singleTask)
            e.gap.perSeed.push_back(e.seen[atOne].perSeed.back() - e.unseen[atOne].perSeed.back()); // NaN if either is
    }
    reportProgress(progress, seeds, seeds, QStringLiteral("training SAFE-MLP"));
    e.applicable = true;
    return e;
}

QString actionSideNotApplicable(const DatasetArrays &data)
{
    if (!data.hasActionSignals)
        return QStringLiteral("no action chunks and no chunk_mse/action_norm signals");
    if (!data.hasOverlappingChunks && !data.dataset->info().signalNames.contains(QLatin1String("chunk_mse")))
        return QStringLiteral("H = K: consecutive chunks do not overlap, so there is no chunk consistency");
    return {};
}

std::vector<TrajectoryActionSide> trajectoryActionSides(const DatasetArrays &data)
{
    std::vector<TrajectoryActionSide> parts;
    for (size_t i = 0; i < data.signals.size(); ++i) {
        const Eigen::VectorXf &c = data.signals[i].consistency;
        TrajectoryActionSide p;
        p.failed = data.failed[i];
        p.stacScore = windowMax(c, taskMinStep(data, int(i)));
        const int T = int(c.size());
        std::array<double, 10> binSum{}, binCount{};
        for (int t = 0; t < T; ++t) {
            const int bin = (10 * t) / T; // t/T in [bin/10, (bin+1)/10)
            binSum[size_t(bin)] += double(c[t]);
            ++binCount[size_t(bin)];
        }
        for (size_t b = 0; b < 10; ++b)
            p.decileMean[b] = binCount[b] > 0 ? binSum[b] / binCount[b] : kNaN;
        parts.push_back(p);
    }
    return parts;
}

ActionSide summariseActionSide(const std::vector<TrajectoryActionSide> &parts, const std::vector<int> &trajectories)
{
    ActionSide a;
    a.applicable = true;
    std::vector<double> s;
    std::vector<int> y;
    // Per decile of t/T and outcome: the sum over trajectories of the trajectory's mean c_t in
    // that decile, and how many trajectories have a timestep there. Averaging per trajectory
    // first keeps long failures from outweighing short successes.
    std::array<std::array<double, 10>, 2> sum{}, count{};
    for (int i : trajectories) {
        const TrajectoryActionSide &p = parts[size_t(i)];
        s.push_back(p.stacScore);
        y.push_back(p.failed);
        for (size_t b = 0; b < 10; ++b) {
            if (!std::isnan(p.decileMean[b])) {
                sum[size_t(p.failed)][b] += p.decileMean[b];
                ++count[size_t(p.failed)][b];
            }
        }
    }
    a.stacAuroc = auroc(s, y);
    double ratioSum = 0.0;
    int defined = 0;
    for (size_t b = 0; b < 10; ++b) {
        const double success = count[0][b] > 0 ? sum[0][b] / count[0][b] : kNaN;
        const double failure = count[1][b] > 0 ? sum[1][b] / count[1][b] : kNaN;
        a.ratio[b] = success > 0.0 ? failure / success : kNaN;
        if (!std::isnan(a.ratio[b])) {
            ratioSum += a.ratio[b];
            ++defined;
        }
    }
    a.meanRatio = defined > 0 ? ratioSum / defined : kNaN;
    return a;
}

ActionSide actionSide(const DatasetArrays &data)
{
    ActionSide a;
    a.reason = actionSideNotApplicable(data);
    if (!a.reason.isEmpty())
        return a;
    std::vector<int> every(data.signals.size());
    for (size_t i = 0; i < every.size(); ++i)
        every[i] = int(i);
    return summariseActionSide(trajectoryActionSides(data), every);
}

} // namespace failurespot
