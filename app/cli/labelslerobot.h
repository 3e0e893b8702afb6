#pragma once

#include <QString>

namespace failurespot {
class LabelStore;
}

namespace failurespot::cli {

// `labels export DB --format lerobot --data FOLDER -o FILE`: the counting label of every episode
// of the LeRobot dataset FOLDER as JSON lines (core/store/lerobotlabels.h). The dataset is opened
// for its fingerprint, its episode indices and its frame rate. Returns the exit code.
int exportLerobotLabels(LabelStore &store, const QString &dataPath, const QString &output);

} // namespace failurespot::cli
