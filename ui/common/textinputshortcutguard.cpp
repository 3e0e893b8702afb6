#include "textinputshortcutguard.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QKeySequenceEdit>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace failurespot {

namespace {

enum class InputKind { None, SingleLine, MultiLine, Stepper, KeyRecorder };

template <typename T>
const T *selfOrAncestor(const QWidget *w)
{
    for (; w; w = w->parentWidget()) {
        if (const auto *match = qobject_cast<const T *>(w)) {
            return match;
        }
        if (w->isWindow()) {
            break;
        }
    }
    return nullptr;
}

InputKind kindOf(const QWidget *w)
{
    if (!w) {
        return InputKind::None;
    }
    // The line edits inside spin boxes and combo boxes take their owner's rule, because
    // PageUp/PageDown step the value there.
    if (selfOrAncestor<QKeySequenceEdit>(w)) {
        return InputKind::KeyRecorder;
    }
    if (const auto *spin = selfOrAncestor<QAbstractSpinBox>(w)) {
        return spin->isReadOnly() ? InputKind::None : InputKind::Stepper;
    }
    if (const auto *combo = selfOrAncestor<QComboBox>(w)) {
        return combo->isEditable() ? InputKind::Stepper : InputKind::None;
    }
    if (const auto *line = qobject_cast<const QLineEdit *>(w)) {
        return line->isReadOnly() ? InputKind::None : InputKind::SingleLine;
    }
    // The viewport is what has focus when a text edit is clicked on some styles.
    const QWidget *editor = w;
    if (!qobject_cast<const QTextEdit *>(editor) && !qobject_cast<const QPlainTextEdit *>(editor)
        && w->parentWidget()) {
        editor = w->parentWidget();
    }
    if (const auto *text = qobject_cast<const QTextEdit *>(editor)) {
        return text->isReadOnly() ? InputKind::None : InputKind::MultiLine;
    }
    if (const auto *plain = qobject_cast<const QPlainTextEdit *>(editor)) {
        return plain->isReadOnly() ? InputKind::None : InputKind::MultiLine;
    }
    return InputKind::None;
}

bool isFunctionKey(int key)
{
    return key >= Qt::Key_F1 && key <= Qt::Key_F35;
}

} // namespace

TextInputShortcutGuard::TextInputShortcutGuard(QObject *parent)
    : QObject(parent)
{
}

TextInputShortcutGuard *TextInputShortcutGuard::install(QObject *target)
{
    auto *guard = new TextInputShortcutGuard(target);
    target->installEventFilter(guard);
    return guard;
}

TextInputShortcutGuard *TextInputShortcutGuard::install(QApplication &app)
{
    return install(static_cast<QObject *>(&app));
}

// Qt's own editors already claim most printable and cursor keys; this guard states the whole
// rule in one place, adds what they leave to the window (PageUp/PageDown in multi-line text and
// spin boxes) and keeps every key, Ctrl ones too, for the key sequence editor.
// The rule:
// - Focus outside a text input: every shortcut fires as usual.
// - A key sequence editor keeps every key, Ctrl ones included, since it is recording one.
// - Any Ctrl, Alt or Meta combination goes to the window: Ctrl+R retrains, Ctrl+F searches,
//   even from the note field (the field's own Ctrl+Z/Ctrl+C are claimed by Qt itself).
// - Bare or Shift-only keys stay in the field (letters, digits, Space, arrows, Home/End,
//   Backspace, Delete, PageUp/PageDown in multi-line text and spin boxes), except:
//   Escape, Tab and F-keys, which a field never uses; Return/Enter in single-line fields and spin
//   boxes, so "save and next" works from the note field (only a multi-line editor keeps Return,
//   for its new line); PageUp/PageDown in a single-line field, which has nothing to page.
bool TextInputShortcutGuard::keepsKey(const QWidget *focus, int key, Qt::KeyboardModifiers modifiers)
{
    const InputKind kind = kindOf(focus);
    if (kind == InputKind::None) {
        return false;
    }
    if (kind == InputKind::KeyRecorder) {
        return true;
    }
    if (modifiers & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        return false;
    }
    switch (key) {
    case Qt::Key_Escape:
    case Qt::Key_Tab:
    case Qt::Key_Backtab:
        return false;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        return kind == InputKind::MultiLine;
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
        return kind != InputKind::SingleLine;
    default:
        return !isFunctionKey(key) && key != Qt::Key_unknown;
    }
}

bool TextInputShortcutGuard::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() != QEvent::ShortcutOverride || !watched->isWidgetType()) {
        return false;
    }
    auto *keyEvent = static_cast<QKeyEvent *>(event);
    if (keepsKey(static_cast<QWidget *>(watched), keyEvent->key(), keyEvent->modifiers())) {
        // Accepting a ShortcutOverride is how a widget says "this key is mine": the shortcut map
        // then delivers it as an ordinary key press instead of triggering an action.
        keyEvent->accept();
        return true;
    }
    return false;
}

} // namespace failurespot
