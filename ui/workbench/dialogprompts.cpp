#include "dialogprompts.h"

#include <QCoreApplication>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>

namespace failurespot {

std::optional<QString> DialogPrompts::askDatabaseUrl(const QString &suggested)
{
    bool ok = false;
    const QString url = QInputDialog::getText(m_parent, tr("Connect to team database"),
                                              tr("PostgreSQL URL (postgresql://user@host:port/database):"), QLineEdit::Normal,
                                              suggested, &ok);
    return ok ? std::optional<QString>(url) : std::nullopt;
}

std::optional<QString> DialogPrompts::askPassword()
{
    bool ok = false;
    const QString password = QInputDialog::getText(m_parent, tr("Connect to team database"), tr("Password (empty for none):"),
                                                   QLineEdit::Password, QString(), &ok);
    return ok ? std::optional<QString>(password) : std::nullopt;
}

void DialogPrompts::showError(const QString &title, const QString &text)
{
    // Window-modal and asynchronous: the error is in front of the annotator, and the event loop
    // (playback, training) keeps running behind it.
    auto *box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, m_parent);
    box->setObjectName(QStringLiteral("errorDialog"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

} // namespace failurespot
