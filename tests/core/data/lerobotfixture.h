#pragma once

#include <QString>

#include <vector>

// Small LeRobot datasets for the tests, written with the test-only parquet writer: the same
// episodes in the v2.1 layout (one parquet file per episode, JSON-lines metadata) or the v3.0
// layout (several episodes per data and video file, parquet metadata).
namespace lerobotfixture {

struct Episode
{
    int index = 0;
    int length = 0;
    int taskIndex = 0;
    bool success = false;
};

struct Spec
{
    std::vector<Episode> episodes = {{0, 12, 0, true}, {1, 7, 1, false}, {2, 9, 0, false}, {3, 5, 1, true}};
    std::vector<QString> tasks = {QStringLiteral("pick the cube"), QStringLiteral("open the drawer")};
    int stateWidth = 3;
    int actionWidth = 2;
    int hiddenWidth = 4;        // observation.hidden: a policy representation for --features
    int episodesPerFile = 3;    // v3.0: the fourth episode starts a second data file
    int rowsPerGroup = 4;       // several row groups per file, episodes crossing them
    bool withVideo = true;      // v3.0: one MJPEG file per data file, 16x16 frames
    bool withImage = true;      // an image feature stored in the parquet (PNG bytes)
    bool imageAsStruct = false; // ... as the HuggingFace Image struct{bytes, path}, not plain bytes
    bool av1Video = false;      // the videos as AV1 in mp4 (LeRobot's own codec), not MJPEG in avi
    bool withSuccess = true;    // next.success per frame (true on a success's last frame)
    double fps = 10.0;
};

// The value of feature column c at frame f of episode e: distinct everywhere, exactly a float.
float stateValue(int episode, int frame, int column);
float actionValue(int episode, int frame, int column);
float hiddenValue(int episode, int frame, int column);
// The grey level of the video and image frame f of episode e.
int frameGrey(int episode, int frame);

// Whether this machine's OpenCV (its FFmpeg backend) can write AV1 for Spec::av1Video.
bool canWriteAv1(const QString &scratchFolder);

void writeV21(const QString &root, const Spec &spec);
void writeV30(const QString &root, const Spec &spec);

// The real LeRobot v2.1 dataset of the shared data folder (../shared/data/lerobot-g1).
inline QString sharedLerobotG1()
{
    return QStringLiteral(FS_SHARED_DATA_DIR "/lerobot-g1");
}

} // namespace lerobotfixture
