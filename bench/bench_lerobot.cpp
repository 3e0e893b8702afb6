// LeRobot benchmarks (issue 27): the real v2.1 dataset ../shared/data/lerobot-g1 opened as it is
// against the same 100 episodes converted to the native HDF5 format in the same run. Two
// numbers each: open the dataset and decode the first frame there is (what the workbench
// needs before it can show anything), and read every episode's state and action columns.
// The converted file goes to argv[1] (default: a temporary folder).
#include "benchutil.h"

#include "data/datasetconversion.h"
#include "data/rolloutdataset.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>

using namespace failurespot;

namespace {

constexpr int kRepeats = 15;

// The first trajectory with a camera, and its frame 0.
void openToFirstFrame(const QString &path)
{
    const auto dataset = openRolloutDataset(path);
    for (int i = 0; i < dataset->size(); ++i) {
        if (dataset->cameraCount(i) > 0) {
            if (dataset->frame(i, 0).empty())
                std::abort();
            return;
        }
    }
    std::abort(); // lerobot-g1 has 8 episodes with video
}

// Every episode's features (observation.state and action) and actions, as training reads them.
void readAllColumns(const QString &path)
{
    const auto dataset = openRolloutDataset(path);
    Eigen::Index rows = 0;
    for (int i = 0; i < dataset->size(); ++i) {
        const TrajectoryData d = dataset->loadTrajectory(i);
        rows += d.features.rows() + d.actions.rows();
    }
    if (rows != 2 * 35965)
        std::abort();
}

} // namespace

int main(int argc, char **argv)
{
    const QString lerobot = QStringLiteral(FS_SHARED_DATA_DIR "/lerobot-g1");
    if (!QFileInfo::exists(lerobot + QStringLiteral("/meta/info.json"))) {
        std::printf("bench_lerobot: %s is absent, nothing measured\n", qPrintable(lerobot));
        return 0;
    }
    QTemporaryDir temporary;
    const QString folder = argc > 1 ? QString::fromLocal8Bit(argv[1]) : temporary.path();
    QDir().mkpath(folder);
    const QString native = QDir(folder).filePath(QStringLiteral("lerobot-g1.h5"));
    {
        const auto source = openRolloutDataset(lerobot);
        convertDataset(*source, native); // videos referenced, as `failurespot-cli convert` does
    }
    printResult("lerobot-g1: open to first frame (AV1)", medianMs(kRepeats, [&](int) { openToFirstFrame(lerobot); }), "ms", "< 500 ms");
    printResult("native copy: open to first frame", medianMs(kRepeats, [&](int) { openToFirstFrame(native); }), "ms", "");
    printResult("lerobot-g1: read state+action, 100 episodes", medianMs(kRepeats, [&](int) { readAllColumns(lerobot); }), "ms", "< 200 ms");
    printResult("native copy: read state+action, 100 episodes", medianMs(kRepeats, [&](int) { readAllColumns(native); }), "ms", "");
    return 0;
}
