#include "labelstore.h"

// LabelStore's team roles (teamroles.h): read from the server, granted by an admin.

namespace failurespot {

TeamRoles LabelStore::serverRoles(QSqlDatabase &db)
{
    if (m_backend.kind() != StoreBackend::Postgres)
        throw StoreError(StoreError::Validation, m_path, QString(), QStringLiteral("roles"),
                         QStringLiteral("a SQLite label file is single-user and has no roles; team roles need a PostgreSQL "
                                        "database (docs/label-store.md \"Roles in team mode\")"));
    return TeamRoles(db, m_path);
}

SessionRole LabelStore::session()
{
    if (m_backend.kind() != StoreBackend::Postgres)
        return SessionRole{};
    QSqlDatabase db = connection();
    return serverRoles(db).session();
}

void LabelStore::grantRole(const QString &login, TeamRole role)
{
    if (role != TeamRole::Annotator && role != TeamRole::Reviewer && role != TeamRole::Admin)
        throw StoreError(StoreError::Validation, m_path, QString(), QStringLiteral("role"),
                         QStringLiteral("%1 cannot be granted (annotator, reviewer or admin)").arg(teamRoleName(role)));
    QSqlDatabase db = connection();
    serverRoles(db).grant(login, role);
}

bool LabelStore::revokeRole(const QString &login)
{
    QSqlDatabase db = connection();
    return serverRoles(db).revoke(login);
}

std::vector<RoleGrant> LabelStore::roleGrants()
{
    QSqlDatabase db = connection();
    return serverRoles(db).grants();
}

} // namespace failurespot
