#pragma once

#include <QStringList>

namespace failurespot::cli {

// `failurespot-cli labels roles DB --grant USER ROLE | --revoke USER | --list`: the team roles of
// a PostgreSQL label database (annotator, reviewer, admin; docs/label-store.md "Roles in team
// mode"). Granting and revoking are an admin's; the server refuses anyone else. Arguments as
// runLabels hands them to a subcommand.
int runLabelsRoles(const QStringList &arguments);

} // namespace failurespot::cli
