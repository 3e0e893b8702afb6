#pragma once

#include "data/rolloutdataset.h"

#include <QCommandLineOption>

#include <memory>

class QCommandLineParser;

namespace failurespot::cli {

// --features COLUMN: a LeRobot dataset's per-frame float vector column (a policy's hidden state
// the user recorded, say) to use as the detector's features instead of the numeric features.
QCommandLineOption featuresOption();

// Opens the dataset a command names, with --features when the parser has it set.
std::unique_ptr<RolloutDataset> openDataset(const QCommandLineParser &parser, const QString &path);

} // namespace failurespot::cli
