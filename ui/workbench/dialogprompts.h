#pragma once

#include "projectprompts.h"

#include <QCoreApplication>

class QWidget;

namespace failurespot {

// ProjectPrompts as the window shows them: input dialogs for the team database, and errors in a
// window-modal box that does not stop the event loop.
class DialogPrompts : public ProjectPrompts
{
    Q_DECLARE_TR_FUNCTIONS(DialogPrompts)

public:
    explicit DialogPrompts(QWidget *parent) : m_parent(parent) {}

    std::optional<QString> askDatabaseUrl(const QString &suggested) override;
    std::optional<QString> askPassword() override;
    void showError(const QString &title, const QString &text) override;

private:
    QWidget *m_parent;
};

} // namespace failurespot
