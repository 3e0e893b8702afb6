#pragma once

#include <QString>

#include <optional>

namespace failurespot {

// What opening a project may have to ask the annotator or tell them. The window answers with
// dialogs (DialogPrompts); a test answers from a script, so ProjectOpener runs without a window.
class ProjectPrompts
{
public:
    virtual ~ProjectPrompts() = default;

    // The team database's postgresql:// URL, `suggested` filled in; none when cancelled.
    virtual std::optional<QString> askDatabaseUrl(const QString &suggested) = 0;
    // The database password (empty for none); none when cancelled.
    virtual std::optional<QString> askPassword() = 0;
    virtual void showError(const QString &title, const QString &text) = 0;
};

} // namespace failurespot
