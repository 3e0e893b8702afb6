// Frame storage choice for the simulator (docs/simulator.md): the same rendered frames stored
// in the rollout file (one gzip chunk per frame) and as one video per trajectory (MPEG-4 and,
// where FFmpeg has an encoder, H.264), compared by bytes per frame and random-access time.
// Usage: bench_framestorage ROLLOUTS.h5 (a simulated file with in-file frames).
#include "benchutil.h"

#include "data/rolloutdataset.h"
#include "data/videoframereader.h"

#include <H5Cpp.h>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <random>

using namespace failurespot;

int main(int argc, char *argv[])
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_framestorage ROLLOUTS.h5\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    auto dataset = openRolloutDataset(path);
    dataset->setFrameCacheCapacity(1);
    const int count = std::min(10, dataset->size());
    long long frames = 0;
    double inFileBytes = 0;
    {
        H5::H5File file(path.toStdString(), H5F_ACC_RDONLY);
        for (int i = 0; i < count; ++i) {
            const TrajectoryInfo &t = dataset->trajectory(i);
            H5::DataSet set = file.openDataSet("data/" + t.key.toStdString() + "/" + t.frameLocation.toStdString());
            inFileBytes += double(set.getStorageSize());
            frames += dataset->frameCount(i);
        }
    }
    std::mt19937 rng(3);
    const double inFileMs = medianMs(301, [&](int) {
        const int i = int(rng() % unsigned(count));
        dataset->frame(i, int(rng() % unsigned(dataset->frameCount(i))));
    });
    std::printf("in-file gzip chunk per frame: %.0f bytes/frame, random frame median=%.3f ms\n", inFileBytes / double(frames), inFileMs);

    QTemporaryDir dir;
    for (const char *codec : {"mp4v", "avc1"}) {
        double bytes = 0;
        bool ok = true;
        std::vector<QString> files;
        for (int i = 0; i < count && ok; ++i) {
            const QString video = dir.filePath(QStringLiteral("%1_%2.mp4").arg(QLatin1String(codec)).arg(i));
            const cv::Mat first = dataset->frame(i, 0);
            cv::VideoWriter writer(video.toStdString(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), 20.0,
                                   cv::Size(first.cols, first.rows));
            if (!writer.isOpened()) {
                ok = false;
                break;
            }
            for (int f = 0; f < dataset->frameCount(i); ++f) {
                cv::Mat bgr;
                cv::cvtColor(dataset->frame(i, f), bgr, cv::COLOR_RGB2BGR);
                writer.write(bgr);
            }
            writer.release();
            bytes += double(QFileInfo(video).size());
            files.push_back(video);
        }
        if (!ok) {
            std::printf("video %s: no encoder in this FFmpeg build\n", codec);
            continue;
        }
        std::vector<std::unique_ptr<VideoFrameReader>> readers;
        for (const QString &f : files)
            readers.push_back(std::make_unique<VideoFrameReader>(f));
        const double ms = medianMs(301, [&](int) {
            auto &reader = *readers[rng() % readers.size()];
            reader.frame(int(rng() % unsigned(reader.frameCount())));
        });
        std::printf("video %s one file per trajectory: %.0f bytes/frame, random frame median=%.3f ms\n", codec, bytes / double(frames), ms);
    }
    return 0;
}
