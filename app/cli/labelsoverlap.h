#pragma once

#include <QStringList>

namespace failurespot::cli {

// `failurespot-cli labels overlap DB [FRACTION] [--dataset FINGERPRINT]`: shows or sets the share
// of trajectories team mode gives to two annotators on purpose (arguments as runLabels hands
// them to a subcommand).
int runLabelsOverlap(const QStringList &arguments);

} // namespace failurespot::cli
