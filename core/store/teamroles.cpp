#include "teamroles.h"

#include "sqlitesupport.h"

#include <map>

namespace failurespot {

using namespace sql;

QString teamRoleName(TeamRole role)
{
    switch (role) {
    case TeamRole::SingleUser:
        return QStringLiteral("single-user");
    case TeamRole::None:
        return QStringLiteral("none");
    case TeamRole::Annotator:
        return QStringLiteral("annotator");
    case TeamRole::Reviewer:
        return QStringLiteral("reviewer");
    case TeamRole::Admin:
        return QStringLiteral("admin");
    }
    return {};
}

std::optional<TeamRole> parseTeamRole(const QString &name)
{
    for (const TeamRole role : {TeamRole::Annotator, TeamRole::Reviewer, TeamRole::Admin})
        if (name == teamRoleName(role))
            return role;
    return std::nullopt;
}

bool SessionRole::mayWriteAs(const QString &annotator) const
{
    return mayReview() || (role == TeamRole::Annotator && annotator == login);
}

bool SessionRole::mayReview() const
{
    return role == TeamRole::Reviewer || mayAdminister();
}

bool SessionRole::mayAdminister() const
{
    return role == TeamRole::Admin || role == TeamRole::SingleUser;
}

TeamRoles::TeamRoles(QSqlDatabase &db, const QString &database)
    : m_db(db)
    , m_database(database)
{
}

SessionRole TeamRoles::session()
{
    // Asked of the server, highest first: pg_has_role counts membership through other roles
    // and a superuser as a member of all.
    QSqlQuery q = run(m_db,
                      QStringLiteral("SELECT session_user, failurespot_has_role('admin'), failurespot_has_role('reviewer'), "
                                     "failurespot_has_role('annotator')"),
                      {}, m_database);
    SessionRole s;
    s.role = TeamRole::None;
    if (!q.next())
        return s;
    s.login = q.value(0).toString();
    s.role = q.value(1).toBool() ? TeamRole::Admin
        : q.value(2).toBool()    ? TeamRole::Reviewer
        : q.value(3).toBool()    ? TeamRole::Annotator
                                 : TeamRole::None;
    return s;
}

void TeamRoles::grant(const QString &login, TeamRole role)
{
    run(m_db, QStringLiteral("SELECT failurespot_grant_role(?, ?)"), {login, teamRoleName(role)}, m_database);
}

bool TeamRoles::revoke(const QString &login)
{
    QSqlQuery q = run(m_db, QStringLiteral("SELECT failurespot_revoke_roles(?)"), {login}, m_database);
    return q.next() && q.value(0).toInt() > 0;
}

std::vector<RoleGrant> TeamRoles::grants()
{
    QSqlQuery q = run(m_db,
                      QStringLiteral("SELECT u.rolname, CASE g.rolname WHEN failurespot_role('admin') THEN 'admin' "
                                     "WHEN failurespot_role('reviewer') THEN 'reviewer' ELSE 'annotator' END "
                                     "FROM pg_auth_members m JOIN pg_roles g ON g.oid = m.roleid JOIN pg_roles u ON u.oid = m.member "
                                     "WHERE u.rolcanlogin AND g.rolname IN (failurespot_role('annotator'), failurespot_role('reviewer'), "
                                     "failurespot_role('admin')) ORDER BY u.rolname"),
                      {}, m_database);
    // One role per login is what grant() keeps; should a hand-made grant add a second, the
    // highest counts, as on the server.
    std::map<QString, TeamRole> highest;
    while (q.next()) {
        const TeamRole role = parseTeamRole(q.value(1).toString()).value_or(TeamRole::Annotator);
        TeamRole &kept = highest.try_emplace(q.value(0).toString(), role).first->second;
        kept = std::max(kept, role);
    }
    std::vector<RoleGrant> out;
    for (const auto &[login, role] : highest)
        out.push_back({login, role});
    return out;
}

} // namespace failurespot
