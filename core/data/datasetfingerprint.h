#pragma once

#include "rolloutdataset.h"

namespace failurespot {

// A content fingerprint of a dataset (SHA-256, hex): its format, policy, shapes, every
// trajectory's key, lengths, task and outcome, and the first trajectory's first feature rows.
// Labels are attached to this, not to a path, so a file renamed or moved keeps its labels and
// a different file of the same name never receives them. Stable across runs and machines.
// A collection (rolloutcollection.h) hashes the first rows of each of its files and not its
// path, so the same files opened as a folder or as a list share their labels.
QString datasetFingerprint(const RolloutDataset &dataset);

} // namespace failurespot
