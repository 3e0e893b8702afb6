// Metrics and bands (issue: selection, conformal alarms, metrics): calibrating the 15 bands on
// 60 held-out successes and evaluating 500 trajectories (T from 30 to 104, as LIBERO-10's pi0
// rollouts) at every alpha, median over 21 runs.
#include "benchutil.h"

#include "conformal/functionalband.h"
#include "eval/metrics.h"

#include <random>

using namespace failurespot;

int main()
{
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> length(30, 104);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<EvaluatedTrajectory> evaluated;
    std::vector<std::pair<int, int>> lengths;
    for (int i = 0; i < 500; ++i) {
        EvaluatedTrajectory t;
        t.key = QStringLiteral("t%1").arg(i);
        t.task = i % 10;
        t.failed = i % 3 == 0;
        const int T = t.failed ? 104 : length(rng);
        t.tDev = t.failed ? T / 3 : -1;
        t.scores.resize(T);
        t.labels.resize(T);
        for (int k = 0; k < T; ++k) {
            t.labels[k] = t.failed && k >= t.tDev ? 1.0f : 0.0f;
            t.scores[k] = 0.6f * t.labels[k] + 0.4f * unit(rng);
        }
        lengths.emplace_back(t.task, T);
        evaluated.push_back(std::move(t));
    }
    std::vector<Eigen::VectorXf> calibration;
    for (int i = 0; i < 60; ++i) {
        Eigen::VectorXf c(length(rng));
        for (Eigen::Index k = 0; k < c.size(); ++k)
            c[k] = 0.4f * unit(rng);
        calibration.push_back(c);
    }
    const auto minSteps = taskMinimumSteps(lengths);
    DetectionMetrics last;
    const double ms = medianMs(21, [&](int) {
        std::vector<ConformalBand> bands;
        for (double a : standardAlphas())
            bands.push_back(calibrateBand(calibration, a, BandQuantile::Linear, 0, 104));
        last = evaluateDetection(evaluated, minSteps, bands);
    });
    printResult("bands + metrics, 500 trajectories x 15 alphas", ms, "ms", "< 100 ms");
    std::printf("(timestamp AUROC %.3f, balanced accuracy at alpha 0.1 %.3f)\n", last.timestampAuroc, last.perAlpha[2].balancedAccuracy);
    return 0;
}
