#pragma once

#include "labelexport.h"

namespace failurespot {

// A Label Studio task list (JSON array): one task per trajectory of the set, and per annotator
// one entry of "annotations" whose result holds a TimelineLabels range per failure segment.
// Ranges are 0-based timestamp indices, both ends inclusive (docs/labels.md).
QByteArray labelStudioTasks(const LabelSet &labels);

} // namespace failurespot
