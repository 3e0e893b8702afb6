#pragma once

#include <QSqlDatabase>
#include <QString>

#include <optional>
#include <vector>

namespace failurespot {

// The team roles of a PostgreSQL label database (docs/label-store.md "Roles in team mode"),
// enforced by the server (grants and triggers of schema step 6), never by this client: these
// values only tell a client what to offer. A SQLite file is single-user: everything is allowed.
enum class TeamRole {
    SingleUser, // a SQLite file
    None,       // a login holding no role of this database: the server refuses even reads
    Annotator,  // reads; writes labels, label events and leases only under its login name
    Reviewer,   // an annotator that may also write other annotators' labels (resolving)
    Admin,      // the taxonomy, migrations, deleting datasets, granting roles
};

// "single-user", "none", "annotator", "reviewer", "admin".
QString teamRoleName(TeamRole role);
// The three grantable roles by name; nullopt otherwise.
std::optional<TeamRole> parseTeamRole(const QString &name);

// Who this connection is, as the server sees it: the login (session_user, empty for SQLite),
// which is the annotator name the server accepts below reviewer, and its role.
struct SessionRole
{
    QString login;
    TeamRole role = TeamRole::SingleUser;

    // Whether a label (or undo/redo) of `annotator` may be written by this session.
    bool mayWriteAs(const QString &annotator) const;
    // Labels of other annotators: resolving conflicts and review states.
    bool mayReview() const;
    // Adding, renaming, retiring failure modes; migrations; deleting datasets; granting roles.
    bool mayAdminister() const;
};

struct RoleGrant
{
    QString login;
    TeamRole role = TeamRole::None;
};

// The roles' SQL over one PostgreSQL connection of a database at schema version 6 or later.
// Grants and revokes are the server's to allow (an admin's ADMIN OPTION); its refusal is
// StoreError(Permission). Errors name `database`.
class TeamRoles
{
public:
    TeamRoles(QSqlDatabase &db, const QString &database);

    SessionRole session();
    // Makes `role` (Annotator, Reviewer or Admin) the login's one role in this database; the
    // login must exist (createuser): otherwise StoreError(NotFound).
    void grant(const QString &login, TeamRole role);
    // Removes the login's role; false when it held none.
    bool revoke(const QString &login);
    // Logins holding a role, by name (superusers are admins without being listed).
    std::vector<RoleGrant> grants();

private:
    QSqlDatabase &m_db;
    QString m_database;
};

} // namespace failurespot
