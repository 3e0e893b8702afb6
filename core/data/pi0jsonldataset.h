#pragma once

#include "rolloutdataset.h"

#include <QHash>
#include <QString>

#include <cstdint>
#include <mutex>
#include <vector>

namespace failurespot {

// The real pi0 LIBERO-10 rollout statistics (one JSON object per line in task_N.jsonl). Each
// line is a trajectory; its per-step statistics are the feature vector, and `chunk_mse` and
// `action_norm` are kept as named signals. Opening indexes the lines and reads their headers;
// the steps of a trajectory are parsed when it is loaded.
class Pi0JsonlDataset : public RolloutDataset
{
public:
    // A folder holding task_*.jsonl files, or one .jsonl file.
    static bool canOpen(const QString &path);
    explicit Pi0JsonlDataset(const QString &path);

    TrajectoryData loadTrajectory(int index) const override;

    // Column order of the feature vector.
    static const QStringList &featureNames();

protected:
    cv::Mat readFrame(int index, int frameIndex) const override;

private:
    struct LineRef
    {
        QString file;
        qint64 offset = 0;
        qint64 length = 0;
        int lineNumber = 0; // 1-based
        QString name;       // the key, or "line N" when the key cannot be read (for errors)
        // The first problem found at open, rethrown by loadTrajectory.
        QString problemField;
        QString problemMessage;
    };
    void indexFile(const QString &file);
    void addLine(const QString &file, const QByteArray &text, qint64 offset, int lineNumber);
    std::vector<LineRef> m_lines; // parallel to m_trajectories
    QHash<QString, int> m_keyIndex; // finds repeated keys while opening
    mutable std::mutex m_mutex;
};

} // namespace failurespot
