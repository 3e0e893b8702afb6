#pragma once

#include "active/roundmodel.h"
#include "store/labelstore.h"

#include <QJsonObject>

#include <vector>

namespace failurespot {

// How a model version's metrics JSON is written and read back (docs/method.md, "The workbench's
// loop", lists the keys): what the Model tab's table and curve show, and what the loop needs again on the next
// retrain (the annotator time behind the version, auto's arm and reward).
QJsonObject versionMetrics(const RoundModel &model, double alpha);
std::vector<RecordedVersion> recordedVersions(const std::vector<ModelVersion> &versions);

} // namespace failurespot
