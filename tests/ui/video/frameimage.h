#pragma once

// A decoded RGB frame as the image the video views should show, for comparing against them.
// Shared by the suites of this folder (one definition for a suite bundle, too).

#include <QImage>

#include <opencv2/core/mat.hpp>

inline QImage frameImage(const cv::Mat &mat)
{
    return QImage(mat.data, mat.cols, mat.rows, int(mat.step), QImage::Format_RGB888).copy();
}
