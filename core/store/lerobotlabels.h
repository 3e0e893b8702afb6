#pragma once

#include "store/labelexport.h"

#include "data/rolloutdataset.h"

#include <QByteArray>

namespace failurespot {

// Labels back to LeRobot users (`labels export --format lerobot`, docs/labels.md): one JSON line
// per episode of `dataset` that has a counting label (countinglabel.h) in `labels`, keyed by
// `episode_index` (and `dataset`, the folder's name, when several LeRobot datasets were opened
// as one), with t_dev and t_rec as `frame_index` and as `timestamp` seconds (frame_index / fps,
// LeRobot's own relation), the outcome and the failure mode. A LeRobot frame is a timestamp here,
// so the label's indices are frame indices. Throws StoreError(Validation) when `dataset` is not a
// LeRobot dataset or a folder of them.
QByteArray lerobotLabelLines(const LabelSet &labels, const RolloutDataset &dataset, const QString &fingerprint);

} // namespace failurespot
