#pragma once

#include <QObject>

class QApplication;
class QWidget;

namespace failurespot {

// Keeps single-key shortcuts (D, R, 1, Space, Left...) from firing while a text field has focus,
// so typing a note never marks an onset. See keepsKey() for the exact rule.
class TextInputShortcutGuard : public QObject
{
    Q_OBJECT

public:
    explicit TextInputShortcutGuard(QObject *parent = nullptr);

    // Installs one guard as an event filter on target (normally the application), owned by it.
    static TextInputShortcutGuard *install(QObject *target);
    static TextInputShortcutGuard *install(QApplication &app);

    // True when focus is a text input that should receive the key itself instead of a
    // window shortcut.
    static bool keepsKey(const QWidget *focus, int key, Qt::KeyboardModifiers modifiers);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
};

} // namespace failurespot
