#include "videoframereader.h"

#include "dataerror.h"

#include <QFile>
#include <QFileInfo>

#include <opencv2/imgproc.hpp>

#include <climits>

namespace failurespot {

namespace {

// A seek costs ~20 ms on the shared AV1 videos (the decoder restarts at the previous keyframe)
// while one grab() costs ~1.4 ms, so skipping up to this many frames forward by grabbing is
// cheaper than seeking. It also keeps sequential playback with small gaps off the seek path.
constexpr int kMaxGrabAhead = 8;

[[noreturn]] void fail(const QString &path, const QString &message)
{
    throw DataError(path, QString(), QStringLiteral("video"), message);
}

bool openCapture(cv::VideoCapture &capture, const QString &path)
{
    // encodeName: OpenCV takes a byte string and hands it to FFmpeg unchanged, so non-ASCII paths
    // must be in the file system's encoding, not whatever toStdString() would produce.
    return capture.open(QFile::encodeName(path).toStdString(), cv::CAP_FFMPEG);
}

// The FFmpeg backend delivers BGR (CAP_PROP_CONVERT_RGB is on by default); other layouts are
// handled so an unusual stream yields a clear error or a correct image rather than garbage.
// cvtColor writes into a freshly allocated Mat, so the result never aliases the decoder's buffer.
cv::Mat toOwnedRgb(const cv::Mat &decoded, const QString &path, int index)
{
    if (decoded.depth() != CV_8U)
        fail(path, QStringLiteral("frame %1 has an unsupported pixel depth (expected 8 bit)").arg(index));
    cv::Mat rgb;
    switch (decoded.channels()) {
    case 3: cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(decoded, rgb, cv::COLOR_BGRA2RGB); break;
    case 1: cv::cvtColor(decoded, rgb, cv::COLOR_GRAY2RGB); break;
    default:
        fail(path, QStringLiteral("frame %1 has an unsupported channel count %2")
                       .arg(index).arg(decoded.channels()));
    }
    return rgb;
}

} // namespace

VideoFrameReader::VideoFrameReader(const QString &path)
    : m_path(path)
{
    const QFileInfo info(path);
    if (!info.exists())
        fail(m_path, QStringLiteral("file does not exist"));
    if (!info.isFile())
        fail(m_path, QStringLiteral("is not a regular file"));
    if (!openCapture(m_capture, m_path))
        fail(m_path, QStringLiteral("cannot open as a video: OpenCV's FFmpeg backend found no "
                                    "decodable video stream (not a video, unsupported codec or "
                                    "corrupt file)"));

    m_fps = m_capture.get(cv::CAP_PROP_FPS);
    m_width = int(m_capture.get(cv::CAP_PROP_FRAME_WIDTH));
    m_height = int(m_capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (m_width <= 0 || m_height <= 0)
        fail(m_path, QStringLiteral("cannot decode the video: the stream reports no frame size"));

    m_frameCount = verifiedFrameCount();
    if (m_frameCount == 0)
        fail(m_path, QStringLiteral("video has zero frames (no frame could be decoded)"));
}

// CAP_PROP_FRAME_COUNT is only the container's claim (the stream's frame count, else duration x
// fps) and is wrong for truncated files, some GIFs and streams without an index. Since frames are
// addressed by index, a wrong count means out-of-range reads or unreachable frames. Checking the
// claim costs one seek and two reads: the claimed last frame must decode and nothing may follow
// it. Only when that fails do we pay for counting by grabbing through the whole file, which is the
// ground truth that sequential decoding, and so index addressing, agrees with.
int VideoFrameReader::verifiedFrameCount()
{
    const double claimed = m_capture.get(cv::CAP_PROP_FRAME_COUNT);
    m_nextIndex = -1; // wherever the probe leaves the decoder, the next frame() seeks
    if (claimed >= 1 && claimed < double(INT_MAX)) {
        const int count = int(claimed);
        cv::Mat probe;
        if (m_capture.set(cv::CAP_PROP_POS_FRAMES, count - 1) && m_capture.read(probe)
            && !probe.empty() && !m_capture.grab())
            return count;
    }

    // Reopen so counting starts at frame 0 whatever state the failed probe left the decoder in.
    m_capture.release();
    if (!openCapture(m_capture, m_path))
        fail(m_path, QStringLiteral("cannot reopen the video to count its frames"));
    int count = 0;
    while (m_capture.grab())
        ++count;
    return count;
}

cv::Mat VideoFrameReader::frame(int index)
{
    const std::lock_guard lock(m_mutex);
    if (index < 0 || index >= m_frameCount)
        fail(m_path, QStringLiteral("frame index %1 is out of range: valid frames are 0 to %2")
                         .arg(index).arg(m_frameCount - 1));

    const int ahead = index - m_nextIndex;
    if (m_nextIndex < 0 || ahead < 0 || ahead > kMaxGrabAhead) {
        m_nextIndex = -1; // a failed seek leaves the position unknown
        if (!m_capture.set(cv::CAP_PROP_POS_FRAMES, index))
            fail(m_path, QStringLiteral("seeking to frame %1 of %2 failed").arg(index).arg(m_frameCount));
        m_nextIndex = index;
    }
    while (m_nextIndex < index) {
        if (!m_capture.grab()) {
            const int failed = m_nextIndex;
            m_nextIndex = -1;
            fail(m_path, QStringLiteral("reading failed mid-file at frame %1 of %2 (while skipping "
                                        "to frame %3): truncated or corrupt data")
                             .arg(failed).arg(m_frameCount).arg(index));
        }
        ++m_nextIndex;
    }

    cv::Mat decoded;
    if (!m_capture.read(decoded) || decoded.empty()) {
        m_nextIndex = -1;
        fail(m_path, QStringLiteral("reading failed mid-file at frame %1 of %2: truncated or "
                                    "corrupt data")
                         .arg(index).arg(m_frameCount));
    }
    ++m_nextIndex;
    return toOwnedRgb(decoded, m_path, index);
}

} // namespace failurespot
