#pragma once

#include <QStringList>

namespace failurespot::cli {

// `failurespot-cli labels migrate --from DB1 --to DB2 [--force]` (arguments as runLabels
// hands them to a subcommand: the program name "failurespot-cli labels migrate" first).
int runLabelsMigrate(const QStringList &arguments);

} // namespace failurespot::cli
