#include "randomreference.h"

#include "active/workbenchjobs.h"

#include <cmath>
#include <random>
#include <set>

namespace failurespot {

RandomReference randomReferenceCurve(const ExperimentData &d, const WorkbenchSplit &split, const WorkbenchLabels &labels,
                                     const Detector &pretrained, int labelsSoFar, const TrainingOptions &options, int draws,
                                     unsigned seed, const std::atomic<bool> *cancel)
{
    RandomReference r;
    std::vector<int> drawFrom;
    if (d.hasTimestampLabels) {
        drawFrom = split.pool;
        r.source = QStringLiteral("ground truth");
    } else {
        for (int i : split.pool)
            if (labels.human.count(i))
                drawFrom.push_back(i);
        r.source = QStringLiteral("your labels");
    }
    bool evaluable = false;
    for (int i : split.evaluation)
        evaluable = evaluable || labels.known(d, i);
    if (labelsSoFar < 1 || drawFrom.empty() || !evaluable)
        return {};
    std::set<int> counts;
    for (int k = 1; k <= 5; ++k)
        counts.insert(std::max(1, int(std::lround(k * std::min<double>(labelsSoFar, drawFrom.size()) / 5.0))));
    std::mt19937 rng(seed * 7919u + 3u);
    for (int count : counts) {
        double sum = 0.0;
        int defined = 0;
        for (int draw = 0; draw < draws; ++draw) {
            if (cancel && cancel->load())
                return r;
            std::vector<int> pick = drawFrom;
            for (size_t i = pick.size(); i > 1; --i)
                std::swap(pick[i - 1], pick[size_t(rng() % unsigned(i))]);
            pick.resize(size_t(count));
            WorkbenchLabels drawn;
            for (int i : pick) {
                const auto human = labels.human.find(i);
                if (human != labels.human.end())
                    drawn.human[i] = human->second;
                else // the file's ground truth, in the form of a human label
                    drawn.human[i] = HumanLabel{i, d.failed[size_t(i)] != 0, d.tDev[size_t(i)], d.dataset->trajectory(i).gtTRec, {}};
            }
            TrainingOptions o = options;
            o.seed = options.seed + unsigned(1000 * count + draw);
            const Detector tuned = fineTuneOnLabels(d, pick, drawn, pretrained, o, nullptr).detector;
            std::vector<Eigen::VectorXf> scores(d.failed.size());
            for (int i : split.evaluation)
                scores[size_t(i)] = tuned.score(d.features.trajectory(i));
            const double auroc = evaluateOnHeldOut(d, split.evaluation, labels, scores).timestampAuroc;
            if (std::isfinite(auroc)) {
                sum += auroc;
                ++defined;
            }
        }
        if (defined > 0)
            r.points.push_back({count, sum / defined, defined});
    }
    return r;
}

} // namespace failurespot
