#include "contactsheet.h"

#include "dataerror.h"

#include <opencv2/imgproc.hpp>

#include <set>

namespace failurespot {

namespace {

constexpr int kLabelWidth = 250;
constexpr int kGap = 4;

void label(cv::Mat &sheet, int y, int height, const TrajectoryInfo &t)
{
    const cv::Scalar ink(30, 30, 30);
    auto line = [&](const QString &text, int row) {
        cv::putText(sheet, text.toStdString(), cv::Point(6, y + 16 + 16 * row), cv::FONT_HERSHEY_SIMPLEX, 0.42, ink, 1, cv::LINE_AA);
    };
    line(t.key, 0);
    line(t.hasSuccess ? (t.success ? QStringLiteral("success") : QStringLiteral("failure")) : QStringLiteral("outcome unknown"), 1);
    if (!t.gtMode.isEmpty())
        line(QStringLiteral("mode: %1").arg(t.gtMode), 2);
    if (t.hasGroundTruth)
        line(QStringLiteral("t_dev %1, t_rec %2 (of T = %3)").arg(t.gtTDev).arg(t.gtTRec).arg(t.numTimestamps), 3);
    (void)height;
}

} // namespace

cv::Mat makeContactSheet(const RolloutDataset &dataset, const std::vector<int> &trajectories,
                         const ContactSheetOptions &options)
{
    if (trajectories.empty())
        throw DataError(dataset.info().path, QString(), QString(), QStringLiteral("no trajectories to show"));
    int frameSize = 0;
    for (int i : trajectories) {
        const TrajectoryInfo &t = dataset.trajectory(i);
        if (t.frameSource == FrameSource::None)
            throw DataError(dataset.info().path, t.key, QStringLiteral("frames"), QStringLiteral("this trajectory has no frames"));
        frameSize = std::max(frameSize, dataset.frame(i, 0).rows);
    }
    const int cell = frameSize * options.scale;
    const int rowHeight = std::max(cell, 80) + kGap;
    cv::Mat sheet(rowHeight * int(trajectories.size()) + kGap, kLabelWidth + options.columns * (cell + kGap) + kGap, CV_8UC3,
                  cv::Scalar(245, 245, 245));
    for (size_t r = 0; r < trajectories.size(); ++r) {
        const int index = trajectories[r];
        const TrajectoryInfo &t = dataset.trajectory(index);
        const TrajectoryData d = dataset.loadTrajectory(index);
        const int y = kGap + int(r) * rowHeight;
        label(sheet, y, rowHeight, t);
        const int frames = dataset.frameCount(index);
        const int devStep = t.gtTDev >= 0 && size_t(t.gtTDev) < d.envStep.size() ? d.envStep[size_t(t.gtTDev)] : -1;
        const int recStep = t.gtTRec >= 0 && size_t(t.gtTRec) < d.envStep.size() ? d.envStep[size_t(t.gtTRec)] : -1;
        for (int c = 0; c < options.columns; ++c) {
            const int f = options.columns == 1 ? 0 : int((long(frames - 1) * c) / (options.columns - 1));
            cv::Mat big;
            cv::resize(dataset.frame(index, f), big, cv::Size(cell, cell), 0, 0, cv::INTER_NEAREST);
            const int x = kLabelWidth + c * (cell + kGap);
            big.copyTo(sheet(cv::Rect(x, y, cell, cell)));
            if (devStep >= 0 && f >= devStep) {
                const bool recovered = recStep >= 0 && f >= recStep;
                cv::rectangle(sheet, cv::Rect(x, y, cell, cell), recovered ? cv::Scalar(40, 160, 60) : cv::Scalar(210, 40, 40), 3);
            }
            cv::putText(sheet, std::to_string(f), cv::Point(x + 3, y + cell - 5), cv::FONT_HERSHEY_SIMPLEX, 0.38,
                        cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
    }
    return sheet;
}

std::vector<int> onePerFailureMode(const RolloutDataset &dataset)
{
    std::vector<int> picks;
    std::set<QString> seen;
    int clean = -1;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (t.gtMode.isEmpty() || t.frameSource == FrameSource::None)
            continue;
        if (t.gtMode == QLatin1String("none")) {
            if (clean < 0 && t.success)
                clean = t.index;
            continue;
        }
        if (!t.success && seen.insert(t.gtMode).second)
            picks.push_back(t.index);
    }
    if (clean >= 0)
        picks.insert(picks.begin(), clean);
    return picks;
}

} // namespace failurespot
