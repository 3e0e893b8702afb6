#include "labelsroles.h"

#include "command.h"
#include "commandoptions.h"

#include "store/labelstore.h"

#include <QCommandLineParser>

namespace failurespot::cli {

namespace {

const QString kLabelsRolesCommand = QStringLiteral("labels roles");

void printGrants(LabelStore &store)
{
    const SessionRole me = store.session();
    out() << QStringLiteral("you: %1 (%2)\n").arg(me.login, teamRoleName(me.role));
    const std::vector<RoleGrant> grants = store.roleGrants();
    for (const RoleGrant &g : grants)
        out() << QStringLiteral("%1  %2\n").arg(g.login, -24).arg(teamRoleName(g.role));
    if (grants.empty())
        out() << QStringLiteral("no login holds a role (superusers act as admins)\n");
}

} // namespace

int runLabelsRoles(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The team roles of a PostgreSQL label database, enforced by the server: an annotator reads and "
        "writes labels under its own login name only; a reviewer may also change other annotators' labels "
        "(resolving conflicts and review states); an admin edits the taxonomy, migrates, deletes datasets "
        "and grants roles. --grant USER ROLE gives the login USER (made with createuser) that one role, "
        "--revoke USER takes it away, --list shows who holds which. Opening the database here also applies "
        "a pending schema step, which is how an admin upgrades an existing team database. A SQLite file is "
        "single-user and has no roles. See docs/label-store.md \"Roles in team mode\"."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("DB"), QStringLiteral("label database (postgresql:// URL)"));
    parser.addPositionalArgument(QStringLiteral("ROLE"), QStringLiteral("with --grant: annotator, reviewer or admin"), QStringLiteral("[ROLE]"));
    const QCommandLineOption grant(QStringLiteral("grant"), QStringLiteral("give login USER the role ROLE"), QStringLiteral("USER"));
    const QCommandLineOption revoke(QStringLiteral("revoke"), QStringLiteral("take login USER's role away"), QStringLiteral("USER"));
    const QCommandLineOption list(QStringLiteral("list"), QStringLiteral("show the logins holding a role (the default)"));
    parser.addOptions({grant, revoke, list});
    parser.process(arguments);
    const QStringList positional = parser.positionalArguments();
    if (int(parser.isSet(grant)) + int(parser.isSet(revoke)) + int(parser.isSet(list)) > 1 || positional.isEmpty()
        || positional.size() != (parser.isSet(grant) ? 2 : 1))
        return usage(parser);
    const QString db = positional.first();
    if (!databaseExists(db))
        return fail(kLabelsRolesCommand, QStringLiteral("%1: no such label database").arg(db));
    LabelStore store(db);
    if (store.role() == TeamRole::SingleUser)
        return fail(kLabelsRolesCommand, QStringLiteral("%1 is a SQLite file: single-user, no roles (team roles need a "
                                                        "postgresql:// database)").arg(db));
    if (parser.isSet(grant)) {
        const std::optional<TeamRole> role = parseTeamRole(positional.at(1));
        if (!role)
            return fail(kLabelsRolesCommand, QStringLiteral("ROLE '%1' is not annotator, reviewer or admin").arg(positional.at(1)));
        store.grantRole(parser.value(grant), *role); // StoreError(Permission) unless an admin asks
        out() << QStringLiteral("%1 is now %2\n").arg(parser.value(grant), teamRoleName(*role));
        return Ok;
    }
    if (parser.isSet(revoke)) {
        const bool held = store.revokeRole(parser.value(revoke));
        out() << (held ? QStringLiteral("%1 holds no role any more\n") : QStringLiteral("%1 held no role\n")).arg(parser.value(revoke));
        return Ok;
    }
    printGrants(store);
    return Ok;
}

} // namespace failurespot::cli
