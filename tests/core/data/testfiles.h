#pragma once

#include "data/trajectory.h"

#include <QString>

#include <vector>

// Builders for rollout files used by the data tests: a valid sample written with the project's
// writer, and small surgical edits (with the HDF5 library directly) that break one thing.
namespace testfiles {

struct Sample
{
    failurespot::DatasetInfo info;
    std::vector<failurespot::TrajectoryInfo> trajectories;
    std::vector<failurespot::TrajectoryData> data;
    std::vector<std::vector<unsigned char>> frames; // per trajectory, N*h*w*3 RGB
    int frameSize = 16;
};

// Three trajectories named demo_10, demo_2, demo1 (written in that order), H = 4, K = 2,
// D = 7, F = 8, 16x16 frames, a "chunk_mse" signal, simulated ground truth.
Sample makeSample(int featureDim = 8);
QString writeSample(const QString &path, const Sample &sample);

void replaceFloatDataset(const QString &file, const QString &path, const std::vector<unsigned long long> &dims,
                         const std::vector<float> &values);
void replaceIntDataset(const QString &file, const QString &path, const std::vector<unsigned long long> &dims,
                       const std::vector<int> &values);
void setIntAttribute(const QString &file, const QString &object, const QString &name, long long value);
void setStringAttribute(const QString &file, const QString &object, const QString &name, const QString &value);
void removeLink(const QString &file, const QString &path);
void removeAttribute(const QString &file, const QString &object, const QString &name);
void writeBytes(const QString &file, const QByteArray &bytes);

} // namespace testfiles
