#pragma once

#include <QString>

#include <stdexcept>

namespace failurespot {

// Every failure of the label store. `kind` lets the UI react (keep the edit and offer "save
// elsewhere" on ReadOnly/Io, show the message on Validation); the text names the database, and
// where it applies the trajectory and the field. Permission is the server's refusal under the
// team roles (docs/label-store.md "Roles in team mode"): not retryable, so not kept for a retry.
class StoreError : public std::runtime_error
{
public:
    enum Kind { Validation, NotFound, Conflict, Busy, ReadOnly, Io, Schema, Permission };

    StoreError(Kind kind, const QString &database, const QString &trajectory, const QString &field,
               const QString &message);

    Kind kind() const { return m_kind; }
    const QString &trajectory() const { return m_trajectory; }
    const QString &field() const { return m_field; }
    QString text() const { return QString::fromUtf8(what()); }

private:
    Kind m_kind;
    QString m_trajectory;
    QString m_field;
};

} // namespace failurespot
