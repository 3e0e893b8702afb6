// Random-access frame latency of VideoFrameReader on the shared robot videos.
// Usage: bench_video [shared-data-folder]; prints one line per video:
//   video <filename> frames=<n> random_frame_ms median=<x> p90=<y>
#include "data/dataerror.h"
#include "data/videoframereader.h"

#include <QFileInfo>
#include <QString>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

namespace {

constexpr int kReads = 200;

double percentile(std::vector<double> values, double q)
{
    std::sort(values.begin(), values.end());
    const std::size_t at = std::min(values.size() - 1, std::size_t(q * double(values.size() - 1) + 0.5));
    return values[at];
}

} // namespace

int main(int argc, char **argv)
{
    QString dataDir;
    if (argc > 1)
        dataDir = QString::fromLocal8Bit(argv[1]);
#ifdef FS_SHARED_DATA_DIR
    else
        dataDir = QStringLiteral(FS_SHARED_DATA_DIR);
#endif
    if (dataDir.isEmpty()) {
        std::fprintf(stderr, "usage: bench_video <shared-data-folder>\n");
        return 2;
    }

    const QString videos[] = {
        QStringLiteral("robot-videos/unitree-g1/episode_000001.mp4"),
        QStringLiteral("robot-videos/unitree-g1/episode_000004.mp4"),
        QStringLiteral("robot-videos/unitree-g1/episode_000029.mp4"),
        QStringLiteral("robot-videos/robomimic-franka/task_can_real.gif"),
        QStringLiteral("robot-videos/robomimic-franka/task_lift_real.gif"),
    };

    int failures = 0;
    for (const QString &relative : videos) {
        const QString path = dataDir + QLatin1Char('/') + relative;
        try {
            // Opening is the warm-up: it loads the codec and touches the file (and probes the
            // last frame), so the timed reads measure steady-state random access only.
            failurespot::VideoFrameReader reader(path);
            std::mt19937 rng(12345u); // same indices on every run
            std::vector<double> ms;
            ms.reserve(kReads);
            for (int i = 0; i < kReads; ++i) {
                const int index = int(rng() % unsigned(reader.frameCount()));
                const auto start = std::chrono::steady_clock::now();
                const cv::Mat frame = reader.frame(index);
                const auto end = std::chrono::steady_clock::now();
                ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
            }
            std::printf("video %s frames=%d random_frame_ms median=%.2f p90=%.2f\n",
                        qPrintable(QFileInfo(path).fileName()), reader.frameCount(),
                        percentile(ms, 0.5), percentile(ms, 0.9));
            std::fflush(stdout);
        } catch (const failurespot::DataError &e) {
            std::fprintf(stderr, "%s\n", e.what());
            ++failures;
        }
    }
    return failures == 0 ? 0 : 1;
}
