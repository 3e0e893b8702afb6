#pragma once

#include <QString>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <mutex>

namespace failurespot {

// Frame-accurate random access to one video file (mp4 with AV1/H.264/MPEG-4, GIF) through
// OpenCV's FFmpeg backend. Frames are addressed by index, never by time x fps. Thread-safe.
// Errors are DataError naming the file and the field "video".
class VideoFrameReader
{
public:
    explicit VideoFrameReader(const QString &path);

    const QString &path() const { return m_path; }
    int frameCount() const { return m_frameCount; }
    double fps() const { return m_fps; }
    int width() const { return m_width; }
    int height() const { return m_height; }

    // RGB, 8-bit, 3 channels, owning its pixels.
    cv::Mat frame(int index);

private:
    int verifiedFrameCount();

    QString m_path;
    std::mutex m_mutex;
    cv::VideoCapture m_capture;
    int m_frameCount = 0;
    double m_fps = 0.0;
    int m_width = 0;
    int m_height = 0;
    int m_nextIndex = 0; // index of the frame the next read() returns
};

} // namespace failurespot
