#include "data/dataerror.h"
#include "experiment/experimentsplit.h"
#include "model/datasetarrays.h"

#include <QTest>

#include <algorithm>

using namespace failurespot;

namespace {

// Metadata only: the split reads task ids and nothing else.
class TaskDataset : public RolloutDataset
{
public:
    // Task t (ids 0..tasks-1) has 5 + t % 3 rollouts (or `rollouts`), stored task after task;
    // with `failEvery` > 0 every failEvery-th rollout of a task is a recorded failure.
    explicit TaskDataset(int tasks, int rollouts = 0, int failEvery = 0)
    {
        for (int task = 0; task < tasks; ++task)
            for (int r = 0; r < (rollouts > 0 ? rollouts : 5 + task % 3); ++r) {
                TrajectoryInfo t;
                t.index = size();
                t.key = QStringLiteral("task%1_%2").arg(task).arg(r);
                t.taskId = task;
                if (failEvery > 0) {
                    t.hasSuccess = true;
                    t.success = r % failEvery != 0;
                }
                m_trajectories.push_back(t);
            }
    }
    TrajectoryData loadTrajectory(int) const override { return {}; }

protected:
    cv::Mat readFrame(int, int) const override { return {}; }
};

} // namespace

// The protocol's task split: 30 % of the tasks seen. Ten tasks keep exactly the split of the
// fixed three-seen-task protocol, so earlier results on 10-task data still hold.
class TestExperimentSplit : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void tenTasksSplitAsBefore_data()
    {
        QTest::addColumn<unsigned>("seed");
        QTest::addColumn<std::vector<int>>("seen");
        QTest::addColumn<std::vector<int>>("train");
        QTest::addColumn<std::vector<int>>("seenEval");
        // Computed by the three-seen-task code of main before the change (commit 57c588f).
        QTest::newRow("seed 0") << 0u << std::vector<int>{1, 3, 5} << std::vector<int>{5, 6, 9, 10, 18, 20, 21, 31, 32, 33, 34}
                                << std::vector<int>{7, 8, 19, 22, 29, 30, 35};
        QTest::newRow("seed 1") << 1u << std::vector<int>{2, 5, 8} << std::vector<int>{11, 12, 14, 16, 30, 31, 32, 35, 47, 49, 50, 52}
                                << std::vector<int>{13, 15, 17, 29, 33, 34, 48, 51, 53};
        QTest::newRow("seed 2") << 2u << std::vector<int>{0, 4, 5} << std::vector<int>{2, 3, 4, 23, 25, 26, 27, 29, 30, 32, 33}
                                << std::vector<int>{0, 1, 24, 28, 31, 34, 35};
        QTest::newRow("seed 3") << 3u << std::vector<int>{1, 6, 8} << std::vector<int>{6, 7, 8, 9, 37, 38, 39, 47, 49, 51, 52}
                                << std::vector<int>{5, 10, 36, 40, 48, 50, 53};
    }

    void tenTasksSplitAsBefore()
    {
        QFETCH(unsigned, seed);
        QFETCH(std::vector<int>, seen);
        QFETCH(std::vector<int>, train);
        QFETCH(std::vector<int>, seenEval);
        const TaskDataset dataset(10);
        const ExperimentSplit s = makeExperimentSplit(dataset, seed);
        QCOMPARE(s.seenTasks, seen);
        QCOMPARE(s.unseenTasks.size(), size_t(7));
        QCOMPARE(s.train, train);
        QCOMPARE(s.seenEval, seenEval);
        for (int i : s.unseenEval)
            QVERIFY(std::find(seen.begin(), seen.end(), dataset.trajectory(i).taskId) == seen.end());
        QCOMPARE(s.train.size() + s.seenEval.size() + s.unseenEval.size(), size_t(dataset.size()));
    }

    void seenShareOfTheTasks_data()
    {
        QTest::addColumn<int>("tasks");
        QTest::addColumn<int>("seen");
        QTest::newRow("2: at least 1 seen and 1 unseen") << 2 << 1;
        QTest::newRow("3") << 3 << 1;
        QTest::newRow("5: 1.5 rounds up") << 5 << 2;
        QTest::newRow("7") << 7 << 2;
        QTest::newRow("10: the paper's 3") << 10 << 3;
        QTest::newRow("12: 3.6 rounds to 4") << 12 << 4;
        QTest::newRow("24") << 24 << 7;
    }

    void seenShareOfTheTasks()
    {
        QFETCH(int, tasks);
        QFETCH(int, seen);
        QCOMPARE(seenTaskCount(tasks), seen);
        const TaskDataset dataset(tasks);
        for (unsigned seed = 0; seed < 3; ++seed) {
            const ExperimentSplit s = makeExperimentSplit(dataset, seed);
            QCOMPARE(int(s.seenTasks.size()), seen);
            QCOMPARE(int(s.unseenTasks.size()), tasks - seen);
        }
    }

    void oneTaskSplitsItsRollouts()
    {
        // 40 rollouts, 14 failures (every third): 60 % of each outcome train, the rest evaluate.
        const TaskDataset dataset(1, 40, 3);
        int failures = 0;
        for (const TrajectoryInfo &t : dataset.trajectories())
            failures += !t.success;
        QCOMPARE(failures, 14);
        std::vector<int> firstTrain;
        for (unsigned seed = 0; seed < 4; ++seed) {
            const ExperimentSplit s = makeExperimentSplit(dataset, seed);
            QVERIFY(s.singleTask);
            QCOMPARE(s.seenTasks, std::vector<int>{0});
            QVERIFY(s.unseenTasks.empty());
            QVERIFY(s.unseenEval.empty());
            QCOMPARE(s.train.size() + s.seenEval.size(), size_t(40));
            int trainFailures = 0;
            for (int i : s.train)
                trainFailures += !dataset.trajectory(i).success;
            QCOMPARE(trainFailures, 8);                  // round(0.6 x 14) = 8.4 -> 8
            QCOMPARE(int(s.train.size()) - trainFailures, 16); // round(0.6 x 26) = 15.6 -> 16
            for (int i : s.train)
                QVERIFY(!std::binary_search(s.seenEval.begin(), s.seenEval.end(), i));
            QVERIFY(std::is_sorted(s.train.begin(), s.train.end()));
            if (seed == 0)
                firstTrain = s.train;
            else
                QVERIFY2(s.train != firstTrain, "the seed does not change the rollout split");
            QCOMPARE(makeExperimentSplit(dataset, seed).train, s.train); // reproducible
        }
    }

    void severalTasksAreNotSingleTask()
    {
        QVERIFY(!makeExperimentSplit(TaskDataset(2), 0).singleTask);
    }
};

QTEST_GUILESS_MAIN(TestExperimentSplit)
#include "tst_experimentsplit.moc"
