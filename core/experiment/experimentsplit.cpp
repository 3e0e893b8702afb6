#include "experimentsplit.h"

#include "data/dataerror.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace failurespot {


namespace {

template <typename T>
void seededShuffle(std::vector<T> &v, std::mt19937 &rng)
{
    // Fisher-Yates on raw mt19937 output, identical on every platform (std::shuffle is not).
    for (size_t i = v.size(); i > 1; --i)
        std::swap(v[i - 1], v[size_t(rng() % unsigned(i))]);
}

size_t trainCut(size_t members, double trainFraction)
{
    return size_t(std::floor(trainFraction * double(members) + 0.5));
}

// One task: its rollouts split within each recorded outcome (failed, succeeded, unknown), so
// both the pool and the held-out set see failures and successes in the file's proportions.
ExperimentSplit singleTaskSplit(const RolloutDataset &dataset, int task, double trainFraction, std::mt19937 &rng)
{
    std::map<int, std::vector<int>> byOutcome;
    for (const TrajectoryInfo &t : dataset.trajectories())
        byOutcome[t.hasSuccess ? int(t.success) : -1].push_back(t.index);
    ExperimentSplit s;
    s.singleTask = true;
    s.seenTasks = {task};
    for (auto &[outcome, members] : byOutcome) {
        seededShuffle(members, rng);
        const size_t cut = trainCut(members.size(), trainFraction);
        s.train.insert(s.train.end(), members.begin(), members.begin() + long(cut));
        s.seenEval.insert(s.seenEval.end(), members.begin() + long(cut), members.end());
    }
    std::sort(s.train.begin(), s.train.end());
    std::sort(s.seenEval.begin(), s.seenEval.end());
    return s;
}

} // namespace

int seenTaskCount(int tasks, double seenFraction)
{
    // Rounded half up, as the protocol's other fractions: 0.3 x 10 = 3 seen (the paper's split).
    const int count = int(std::floor(seenFraction * double(tasks) + 0.5));
    return std::clamp(count, 1, std::max(1, tasks - 1));
}

ExperimentSplit makeExperimentSplit(const RolloutDataset &dataset, unsigned seed, double seenFraction, double trainFraction)
{
    if (!(seenFraction > 0.0 && seenFraction < 1.0))
        throw DataError(dataset.info().path, QString(), QStringLiteral("task_id"),
                        QStringLiteral("the seen share of the tasks must lie in (0, 1), got %1").arg(seenFraction));
    std::map<int, std::vector<int>> byTask;
    for (const TrajectoryInfo &t : dataset.trajectories())
        byTask[t.taskId].push_back(t.index);
    std::vector<int> tasks;
    for (const auto &[task, members] : byTask)
        tasks.push_back(task);
    if (tasks.empty())
        throw DataError(dataset.info().path, QString(), QStringLiteral("task_id"), QStringLiteral("the dataset has no trajectories"));
    std::mt19937 rng(seed * 7919u + 17u);
    if (tasks.size() == 1)
        return singleTaskSplit(dataset, tasks.front(), trainFraction, rng);
    const int seenCount = seenTaskCount(int(tasks.size()), seenFraction);
    seededShuffle(tasks, rng);
    ExperimentSplit s;
    s.seenTasks.assign(tasks.begin(), tasks.begin() + seenCount);
    s.unseenTasks.assign(tasks.begin() + seenCount, tasks.end());
    std::sort(s.seenTasks.begin(), s.seenTasks.end());
    std::sort(s.unseenTasks.begin(), s.unseenTasks.end());
    for (int task : s.seenTasks) {
        std::vector<int> members = byTask[task];
        seededShuffle(members, rng);
        const size_t cut = trainCut(members.size(), trainFraction);
        s.train.insert(s.train.end(), members.begin(), members.begin() + long(cut));
        s.seenEval.insert(s.seenEval.end(), members.begin() + long(cut), members.end());
    }
    for (int task : s.unseenTasks)
        s.unseenEval.insert(s.unseenEval.end(), byTask[task].begin(), byTask[task].end());
    for (auto *v : {&s.train, &s.seenEval, &s.unseenEval})
        std::sort(v->begin(), v->end());
    return s;
}

} // namespace failurespot
