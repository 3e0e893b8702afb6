#pragma once

#include <QStringList>

namespace failurespot::cli {

// `failurespot-cli labels modes DB [--add ID NAME | --rename ID NAME | --retire ID | --restore ID]`:
// lists or edits the database's failure-mode taxonomy (arguments as runLabels hands them to a
// subcommand). Every edit is one change in the taxonomy's event log.
int runLabelsModes(const QStringList &arguments);

} // namespace failurespot::cli
