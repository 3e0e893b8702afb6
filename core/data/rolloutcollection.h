#pragma once

#include "rolloutdataset.h"

#include <memory>
#include <utility>
#include <vector>

namespace failurespot {

// Several rollout files of one policy opened as one dataset: a folder of .h5/.hdf5 files or a
// comma-separated list of files (one file per task is how real rollouts often arrive). Each
// member opens with its own reader; they must agree on H, K, D, F, the signal names and the
// feature fields, else opening throws a DataError naming the member and the field. Members are
// taken in natural order of their file names, whatever order a list gives, so a folder and a
// list of the same files are the same dataset (same keys, same order, same fingerprint).
// Trajectory keys are "<file base name>/<key in the file>"; task ids are the files' own.
class RolloutCollection : public RolloutDataset
{
public:
    // `path` is what the user named (the folder, or the list as given); `members` the files.
    // `featureColumn` is passed to every member (LeRobot datasets' --features).
    RolloutCollection(const QString &path, QStringList members, const QString &featureColumn = QString());

    // The .h5/.hdf5 files directly in `folder`, in natural order (empty if none).
    static QStringList rolloutFilesIn(const QString &folder);
    // The files of a comma-separated list, trimmed, empty entries dropped.
    static QStringList splitList(const QString &list);

    TrajectoryData loadTrajectory(int index) const override;

    int memberCount() const { return int(m_members.size()); }
    const RolloutDataset &member(int i) const { return *m_members[size_t(i)]; }
    // Where each member's trajectories begin in the collection, plus the end: member m holds
    // [offsets[m], offsets[m + 1]).
    std::vector<int> memberOffsets() const;

protected:
    cv::Mat readFrame(int index, int frameIndex) const override;
    int readFrameCount(int index) const override;
    cv::Mat readCameraFrame(int index, int camera, int frameIndex) const override;
    int readCameraFrameCount(int index, int camera) const override;

private:
    void checkAgrees(const RolloutDataset &member) const;
    void addMember(const RolloutDataset &member, int memberIndex, const QString &prefix);

    std::vector<std::unique_ptr<RolloutDataset>> m_members;
    std::vector<std::pair<int, int>> m_source; // per trajectory: member, index in the member
};

} // namespace failurespot
