#include "simtestsupport.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QTemporaryDir>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <QTest>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <limits>

using namespace failurespot;
using namespace simtestsupport;

Q_DECLARE_METATYPE(std::vector<failurespot::SimCamera>)

namespace {

SimulationOptions small(const QString &policy, int threads)
{
    SimulationOptions o;
    o.policy = policy;
    o.tasks = 3;
    o.rolloutsPerTask = 4;
    o.seed = 11;
    o.featureDim = 32;
    o.frameSize = 32;
    o.threads = threads;
    return o;
}

// All ten tasks of `policy` with neither features nor frames: what the outcome and action
// statistics are measured on.
SimulationOptions actionsOnly(const QString &policy, int rolloutsPerTask)
{
    SimulationOptions o;
    o.policy = policy;
    o.rolloutsPerTask = rolloutsPerTask;
    o.featureDim = 0;
    o.frameSize = 0;
    o.threads = 2;
    return o;
}

} // namespace

class TestSimulator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void deterministicAcrossThreads()
    {
        for (const QString &policy : PolicyProfile::names()) {
            const auto a = simulateAll(small(policy, 1));
            const auto b = simulateAll(small(policy, 2));
            const auto c = simulateAll(small(policy, 1));
            QCOMPARE(a.size(), size_t(12));
            for (size_t i = 0; i < a.size(); ++i) {
                for (const auto *other : {&b[i], &c[i]}) {
                    QCOMPARE(a[i].data.actions, other->data.actions);
                    QCOMPARE(a[i].data.chunks, other->data.chunks);
                    QCOMPARE(a[i].data.features, other->data.features);
                    QCOMPARE(a[i].data.envStep, other->data.envStep);
                    QVERIFY(a[i].frames == other->frames);
                    QCOMPARE(a[i].info.gtTDev, other->info.gtTDev);
                    QCOMPARE(a[i].info.gtTRec, other->info.gtTRec);
                }
            }
            SimulationOptions reseeded = small(policy, 1);
            reseeded.seed = 12;
            QVERIFY(simulateAll(reseeded)[0].data.actions != a[0].data.actions);
        }
    }

    void successRatesLabelsAndModes()
    {
        const std::map<QString, std::pair<double, FailureMode>> targets = {
            {QStringLiteral("pi0"), {0.814, FailureMode::RepeatedGrasp}},
            {QStringLiteral("pi0-fast"), {0.614, FailureMode::Swinging}},
            {QStringLiteral("openvla"), {0.538, FailureMode::Stagnation}}};
        std::array<int, kFailureModeCount> allModes{};
        for (const auto &[policy, target] : targets) {
            const SimulationOptions o = actionsOnly(policy, 50);
            int successes = 0, recovered = 0;
            std::array<int, kFailureModeCount> failedModes{};
            const int H = PolicyProfile::byName(policy)->chunkSize;
            RolloutSimulator(o).run([&](SimulatedRollout &&r) {
                const TrajectoryInfo &t = r.info;
                QVERIFY2(t.success == r.plannedSuccess, qPrintable(t.key + u' ' + failureModeName(r.mode)));
                QCOMPARE(int(r.data.actions.rows()), t.numSamples);
                QCOMPARE(int(r.data.envStep.size()), t.numTimestamps);
                QCOMPARE(int(r.data.chunks.rows()), t.numTimestamps);
                QCOMPARE(int(r.data.chunks.cols()), H * 7);
                QVERIFY(t.gtTDev < t.numTimestamps);
                if (t.success) {
                    ++successes;
                    QVERIFY(t.numSamples < o.stepLimit);
                    if (r.mode == FailureMode::None) {
                        QCOMPARE(t.gtTDev, -1);
                        QCOMPARE(t.gtTRec, -1);
                    } else {
                        ++recovered;
                        QVERIFY(t.gtTDev >= 0);
                        QVERIFY(t.gtTRec > t.gtTDev && t.gtTRec <= t.numTimestamps);
                    }
                } else {
                    QCOMPARE(t.numSamples, o.stepLimit); // failures run to the step limit
                    QVERIFY(t.gtTDev >= 0);
                    QCOMPARE(t.gtTRec, -1);
                    ++failedModes[size_t(r.mode)];
                }
                ++allModes[size_t(r.mode)];
            });
            const double rate = successes / 500.0;
            qInfo("%s: success rate %.1f %% (target %.1f %%), %d recovered", qPrintable(policy), 100 * rate,
                  100 * target.first, recovered);
            QVERIFY2(std::abs(rate - target.first) <= 0.03, qPrintable(policy));
            QVERIFY(recovered > 0);
            const auto top = std::max_element(failedModes.begin(), failedModes.end());
            QCOMPARE(FailureMode(top - failedModes.begin()), target.second);
        }
        for (int m = 0; m < kFailureModeCount; ++m)
            QVERIFY2(allModes[size_t(m)] > 0, qPrintable(failureModeName(FailureMode(m))));
    }

    void swingingIsInconsistentAndStagnationIsStill()
    {
        const SimulationOptions o = actionsOnly(QStringLiteral("pi0"), 20);
        double healthy = 0, swing = 0, moving = 0, still = 0, calm = 0, wild = 0;
        double cleanToggles = 0, retryToggles = 0;
        int swings = 0, stalls = 0, cleans = 0, retries = 0;
        // Gripper open/close switches per 100 env steps of rows [from, to).
        auto toggleRate = [](const SimulatedRollout &r, int from, int to) {
            int switches = 0;
            for (int n = from + 1; n < to; ++n)
                switches += (r.data.actions(n, 6) > 0) != (r.data.actions(n - 1, 6) > 0);
            return 100.0 * switches / std::max(1, to - from);
        };
        RolloutSimulator(o).run([&](SimulatedRollout &&r) {
            if (r.info.success && r.mode == FailureMode::None) {
                cleanToggles += toggleRate(r, 0, int(r.data.actions.rows()));
                ++cleans;
                return;
            }
            if (!r.info.success && r.mode == FailureMode::RepeatedGrasp) {
                retryToggles += toggleRate(r, r.data.envStep[size_t(r.info.gtTDev)], int(r.data.actions.rows()));
                ++retries;
                return;
            }
            if (r.info.success || r.overrideBegin < 2)
                return;
            const int K = 5;
            if (r.mode == FailureMode::Swinging) {
                healthy += chunkOverlapDifference(r.data, K, 1, r.info.gtTDev, false);
                swing += chunkOverlapDifference(r.data, K, r.overrideBegin + 1, r.overrideEnd, false);
                const auto &a = r.data.actions;
                const int from = r.data.envStep[size_t(r.overrideBegin)];
                calm += a.topRows(from).leftCols(3).rowwise().norm().mean();
                wild += a.bottomRows(a.rows() - from).leftCols(3).rowwise().norm().mean();
                ++swings;
            } else if (r.mode == FailureMode::Stagnation) {
                const auto &a = r.data.actions;
                const int from = r.data.envStep[size_t(r.overrideBegin)];
                moving += a.topRows(from).leftCols(3).rowwise().norm().mean();
                still += a.bottomRows(a.rows() - from).leftCols(3).rowwise().norm().mean();
                ++stalls;
            }
        });
        QVERIFY(swings > 0 && stalls > 0 && cleans > 0 && retries > 0);
        qInfo("chunk inconsistency healthy %.4f swinging %.4f; |a| moving %.4f stagnating %.4f; "
              "|a| before a swing %.4f during %.4f; gripper switches per 100 steps clean %.2f retrying %.2f",
              healthy / swings, swing / swings, moving / stalls, still / stalls, calm / swings, wild / swings,
              cleanToggles / cleans, retryToggles / retries);
        QVERIFY(swing > 3 * healthy);          // swinging: inconsistent chunks
        QVERIFY(wild > 1.5 * calm);            // ... and large actions
        QVERIFY(still < 0.2 * moving);         // stagnation: near-zero actions
        QVERIFY(retryToggles / retries > 1.5 * cleanToggles / cleans); // repeated grasps
    }

    // The V1 model's defining property (the calibrated V2 shows an unlucky start earlier:
    // tst_calibratedsimulator).
    void v1FeaturesDriftOnlyAfterTheDeviation()
    {
        SimulationOptions o;
        o.policy = QStringLiteral("pi0");
        o.featureModel = FeatureModel::V1;
        o.tasks = 2;
        o.rolloutsPerTask = 30;
        o.featureDim = 64;
        o.frameSize = 0;
        const auto all = simulateAll(o);
        // Distance from a row to the nearest row of any clean success of the same task.
        const auto nearestClean = [&](int task, const Eigen::RowVectorXf &row, const SimulatedRollout *self) {
            float best = std::numeric_limits<float>::max();
            for (const SimulatedRollout &r : all)
                if (&r != self && r.info.taskId == task && r.mode == FailureMode::None)
                    best = std::min(best, (r.data.features.rowwise() - row).rowwise().norm().minCoeff());
            return double(best);
        };
        double clean = 0, before = 0, after = 0;
        int nClean = 0, nBefore = 0, nAfter = 0;
        for (const SimulatedRollout &r : all) {
            const RowMatrixXf &f = r.data.features;
            const int dev = r.info.gtTDev;
            for (int t = 0; t < f.rows(); t += 3) {
                const double d = nearestClean(r.info.taskId, f.row(t), &r);
                if (r.mode == FailureMode::None) {
                    clean += d, ++nClean;
                } else if (!r.info.success && t <= dev) {
                    before += d, ++nBefore;
                } else if (!r.info.success && t >= dev + 20) {
                    after += d, ++nAfter;
                }
            }
        }
        QVERIFY(nClean > 0 && nBefore > 0 && nAfter > 0);
        qInfo("nearest clean row: clean %.3f, failing before t_dev %.3f, 20+ after t_dev %.3f",
              clean / nClean, before / nBefore, after / nAfter);
        QVERIFY(before / nBefore < 1.5 * clean / nClean);
        QVERIFY(after / nAfter > 2.0 * before / nBefore);
        // Tasks shift the distribution: the task means are further apart than the row noise.
        Eigen::RowVectorXf mean[2] = {Eigen::RowVectorXf::Zero(64), Eigen::RowVectorXf::Zero(64)};
        int rows[2] = {0, 0};
        for (const SimulatedRollout &r : all) {
            mean[r.info.taskId] += r.data.features.colwise().sum();
            rows[r.info.taskId] += int(r.data.features.rows());
        }
        QVERIFY(((mean[0] / rows[0]) - (mean[1] / rows[1])).norm() > 0.5);
    }

    void framesShowTheMovingGripper()
    {
        SimulationOptions o = small(QStringLiteral("pi0"), 1);
        o.frameSize = 64;
        const SimulatedRollout r = RolloutSimulator(o).simulate(0);
        const size_t bytes = 64 * 64 * 3;
        QCOMPARE(r.frames.size(), bytes * size_t(r.info.numSamples));
        const cv::Mat first(64, 64, CV_8UC3, const_cast<std::uint8_t *>(r.frames.data()));
        const cv::Mat later(64, 64, CV_8UC3, const_cast<std::uint8_t *>(r.frames.data() + 30 * bytes));
        cv::Scalar mean, stddev;
        cv::meanStdDev(first, mean, stddev);
        QVERIFY(stddev[0] + stddev[1] + stddev[2] > 10); // not blank
        QVERIFY(cv::norm(first, later, cv::NORM_L1) > 1000); // the gripper moved
        // A contact sheet of every 20th frame, for looking at the renderer by eye.
        std::vector<cv::Mat> sheet;
        for (int i = 0; i < r.info.numSamples; i += 20)
            sheet.push_back(cv::Mat(64, 64, CV_8UC3, const_cast<std::uint8_t *>(r.frames.data() + size_t(i) * bytes)));
        cv::Mat row, bgr;
        cv::hconcat(sheet, row);
        cv::cvtColor(row, bgr, cv::COLOR_RGB2BGR);
        cv::imwrite(FS_TEST_BINARY_DIR "/tst_simulator_frames.png", bgr);
    }

    void wristCameraFollowsTheGripper()
    {
        SimulationOptions one = small(QStringLiteral("pi0"), 1);
        one.frameSize = 64;
        SimulationOptions two = one;
        two.cameras = {SimCamera::AgentView, SimCamera::Wrist};
        const SimulatedRollout a = RolloutSimulator(one).simulate(2);
        const SimulatedRollout b = RolloutSimulator(two).simulate(2);
        const SimulatedRollout again = RolloutSimulator(two).simulate(2);
        // A second camera changes nothing else: same actions, same agent view.
        QCOMPARE(b.data.actions, a.data.actions);
        QVERIFY(b.frames == a.frames);
        QVERIFY(a.moreFrames.empty());
        QCOMPARE(b.moreFrames.size(), size_t(1));
        const std::vector<std::uint8_t> &wrist = b.moreFrames[0];
        QCOMPARE(wrist.size(), b.frames.size());
        QVERIFY(wrist == again.moreFrames[0]); // deterministic per seed
        const size_t bytes = 64 * 64 * 3;
        const auto image = [&](const std::vector<std::uint8_t> &frames, int f) {
            return cv::Mat(64, 64, CV_8UC3, const_cast<std::uint8_t *>(frames.data() + size_t(f) * bytes));
        };
        const int later = std::min(40, b.info.numSamples - 1);
        QVERIFY(cv::norm(image(wrist, 0), image(b.frames, 0), cv::NORM_L1) > 1000); // another view
        QVERIFY(cv::norm(image(wrist, 0), image(wrist, later), cv::NORM_L1) > 1000); // it moves
        // Agent view over wrist view every 20th frame, for looking at the cameras by eye.
        std::vector<cv::Mat> top, bottom;
        for (int i = 0; i < b.info.numSamples; i += 20) {
            top.push_back(image(b.frames, i));
            bottom.push_back(image(wrist, i));
        }
        cv::Mat rows[2], sheet, bgr;
        cv::hconcat(top, rows[0]);
        cv::hconcat(bottom, rows[1]);
        cv::vconcat(rows, 2, sheet);
        cv::cvtColor(sheet, bgr, cv::COLOR_RGB2BGR);
        cv::imwrite(FS_TEST_BINARY_DIR "/tst_simulator_cameras.png", bgr);
    }

    void camerasAreChecked_data()
    {
        QTest::addColumn<std::vector<SimCamera>>("cameras");
        QTest::newRow("none") << std::vector<SimCamera>{};
        QTest::newRow("repeated") << std::vector<SimCamera>{SimCamera::Wrist, SimCamera::Wrist};
    }

    void camerasAreChecked()
    {
        QFETCH(std::vector<SimCamera>, cameras);
        SimulationOptions o = small(QStringLiteral("pi0"), 1);
        o.cameras = cameras;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, RolloutSimulator{o});
        QVERIFY(FrameRenderer::cameraByName(QStringLiteral("wrist")) == std::optional<SimCamera>(SimCamera::Wrist));
        QVERIFY(!FrameRenderer::cameraByName(QStringLiteral("top")));
    }

    void twoCameraFileReadsBack()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cameras.h5"));
        SimulationOptions o = small(QStringLiteral("pi0"), 2);
        o.tasks = 1;
        o.cameras = {SimCamera::AgentView, SimCamera::Wrist};
        const RolloutSimulator simulator(o);
        simulator.write(path, {});
        const auto dataset = openRolloutDataset(path);
        QCOMPARE(dataset->info().cameraNames, QStringList({QStringLiteral("agentview"), QStringLiteral("wrist")}));
        const size_t bytes = 32 * 32 * 3;
        for (int i = 0; i < dataset->size(); ++i) {
            QCOMPARE(dataset->cameraNames(i), dataset->info().cameraNames);
            const SimulatedRollout expected = simulator.simulate(i);
            const int f = dataset->trajectory(i).numSamples / 2;
            for (int c = 0; c < 2; ++c) {
                QCOMPARE(dataset->frameCount(i, c), dataset->trajectory(i).numSamples);
                const cv::Mat frame = dataset->frame(i, c, f);
                const std::vector<std::uint8_t> &pixels = c == 0 ? expected.frames : expected.moreFrames[0];
                QVERIFY(std::memcmp(frame.data, pixels.data() + size_t(f) * bytes, bytes) == 0);
            }
        }
    }

    void writtenFileReopens()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sim.h5"));
        SimulationOptions o = small(QStringLiteral("pi0-fast"), 2);
        const RolloutSimulator simulator(o);
        const SimulationSummary summary = simulator.write(path, {});
        QCOMPARE(summary.written, 12);
        const auto dataset = openRolloutDataset(path);
        QCOMPARE(dataset->size(), 12);
        QCOMPARE(dataset->info().policy, QStringLiteral("pi0-fast"));
        QCOMPARE(dataset->info().chunkSize, 10);
        QCOMPARE(dataset->info().execSteps, 5);
        for (int i = 0; i < dataset->size(); ++i) {
            const TrajectoryInfo &t = dataset->trajectory(i);
            QVERIFY2(t.problems.isEmpty(), qPrintable(t.problems.join(u'\n')));
            const SimulatedRollout expected = simulator.simulate(dataset->indexOf(t.key));
            QCOMPARE(t.gtTDev, expected.info.gtTDev);
            QCOMPARE(t.gtTRec, expected.info.gtTRec);
            QCOMPARE(t.task, expected.info.task);
            QCOMPARE(dataset->loadTrajectory(i).actions, expected.data.actions);
            QCOMPARE(dataset->frameCount(i), t.numSamples);
            QCOMPARE(dataset->frame(i, 0).cols, 32);
        }
    }
};

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
