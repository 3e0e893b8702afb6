#include "actionregistry.h"
#include "testsettings.h"
#include "textinputshortcutguard.h"
#include "workbenchactions.h"

#include <QAction>
#include <QApplication>
#include <QKeySequenceEdit>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QVBoxLayout>

using namespace failurespot;

// Key presses go through the real shortcut machinery: a shown, active window holding the
// registry's actions, with the guard installed on the application as the workbench does.
class TestTextInputShortcutGuard : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();

    void bareKeysRespectTextFields_data();
    void bareKeysRespectTextFields();
    void typedTextLandsInTheField();
};

void TestTextInputShortcutGuard::initTestCase()
{
    testing::isolateSettings("tst_textinputshortcutguard");
    TextInputShortcutGuard::install(*qobject_cast<QApplication *>(QCoreApplication::instance()));
}

void TestTextInputShortcutGuard::bareKeysRespectTextFields_data()
{
    QTest::addColumn<QString>("focus");
    QTest::addColumn<int>("key");
    QTest::addColumn<int>("modifiers");
    QTest::addColumn<QString>("id");
    QTest::addColumn<bool>("fires");

    const int none = Qt::NoModifier;
    const auto row = [](const char *name, const char *focus, Qt::Key key, int mods, const char *id, bool fires) {
        QTest::newRow(name) << QString::fromLatin1(focus) << int(key) << mods << QString::fromLatin1(id) << fires;
    };
    using namespace actions;
    row("plain widget: D marks the onset", "plain", Qt::Key_D, none, labelMarkDev, true);
    row("plain widget: Space plays", "plain", Qt::Key_Space, none, playbackToggle, true);
    row("plain widget: Left steps back", "plain", Qt::Key_Left, none, playbackStepBack, true);
    row("plain widget: 1 sets the outcome", "plain", Qt::Key_1, none, labelOutcomeClean, true);
    row("line edit: D is typed", "line", Qt::Key_D, none, labelMarkDev, false);
    row("line edit: Shift+D is typed", "line", Qt::Key_D, Qt::ShiftModifier, labelMarkDev, false);
    row("line edit: Space is typed", "line", Qt::Key_Space, none, playbackToggle, false);
    row("line edit: 1 is typed", "line", Qt::Key_1, none, labelOutcomeClean, false);
    row("line edit: [ is typed", "line", Qt::Key_BracketLeft, none, playbackSlower, false);
    row("line edit: Left moves the cursor", "line", Qt::Key_Left, none, playbackStepBack, false);
    row("line edit: Shift+Left selects", "line", Qt::Key_Left, Qt::ShiftModifier, playbackStepBack10, false);
    row("line edit: Backspace deletes", "line", Qt::Key_Backspace, none, labelClearMarks, false);
    row("line edit: Home moves the cursor", "line", Qt::Key_Home, none, playbackHome, false);
    row("line edit: Ctrl+R retrains", "line", Qt::Key_R, Qt::ControlModifier, modelRetrain, true);
    row("line edit: Return saves and goes on", "line", Qt::Key_Return, none, labelSaveNext, true);
    row("line edit: Enter saves and goes on", "line", Qt::Key_Enter, Qt::KeypadModifier, labelSaveNext, true);
    row("line edit: PageDown goes to the next", "line", Qt::Key_PageDown, none, queueNext, true);
    row("line edit: F1 shows the shortcuts", "line", Qt::Key_F1, none, helpShortcuts, true);
    row("read-only line edit: D marks the onset", "readonly", Qt::Key_D, none, labelMarkDev, true);
    row("text area: D is typed", "text", Qt::Key_D, none, labelMarkDev, false);
    row("text area: Return is a new line", "text", Qt::Key_Return, none, labelSaveNext, false);
    row("text area: PageDown scrolls", "text", Qt::Key_PageDown, none, queueNext, false);
    row("text area: Space is typed", "text", Qt::Key_Space, none, playbackToggle, false);
    row("text area: Ctrl+R retrains", "text", Qt::Key_R, Qt::ControlModifier, modelRetrain, true);
    row("spin box: 3 is typed", "spin", Qt::Key_3, none, labelOutcomeFailure, false);
    row("spin box: PageUp steps the value", "spin", Qt::Key_PageUp, none, queuePrevious, false);
    row("spin box: Return saves and goes on", "spin", Qt::Key_Return, none, labelSaveNext, true);
    row("key sequence edit: Ctrl+R is recorded", "keys", Qt::Key_R, Qt::ControlModifier, modelRetrain, false);
}

void TestTextInputShortcutGuard::bareKeysRespectTextFields()
{
    QFETCH(QString, focus);
    QFETCH(int, key);
    QFETCH(int, modifiers);
    QFETCH(QString, id);
    QFETCH(bool, fires);

    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *plain = new QWidget(&window);
    plain->setFocusPolicy(Qt::StrongFocus);
    auto *line = new QLineEdit(&window);
    auto *readOnly = new QLineEdit(QStringLiteral("fixed"), &window);
    readOnly->setReadOnly(true);
    auto *text = new QPlainTextEdit(&window);
    auto *spin = new QSpinBox(&window);
    auto *keys = new QKeySequenceEdit(&window);
    const std::map<QString, QWidget *> widgets{{QStringLiteral("plain"), plain}, {QStringLiteral("line"), line},
                                               {QStringLiteral("readonly"), readOnly}, {QStringLiteral("text"), text},
                                               {QStringLiteral("spin"), spin}, {QStringLiteral("keys"), keys}};
    for (const auto &entry : widgets) {
        layout->addWidget(entry.second);
    }

    ActionRegistry registry;
    registerWorkbenchActions(registry);
    registry.addAllTo(&window);
    QAction *action = registry.action(id);
    QVERIFY(action);
    QSignalSpy triggered(action, &QAction::triggered);

    window.show();
    QApplication::setActiveWindow(&window);
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QWidget *target = widgets.at(focus);
    target->setFocus();
    QTRY_VERIFY(target->hasFocus() || target->isAncestorOf(QApplication::focusWidget()));

    QTest::keyClick(QApplication::focusWidget(), Qt::Key(key), Qt::KeyboardModifiers(modifiers));
    QCOMPARE(triggered.count(), fires ? 1 : 0);
}

void TestTextInputShortcutGuard::typedTextLandsInTheField()
{
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *line = new QLineEdit(&window);
    auto *text = new QPlainTextEdit(&window);
    layout->addWidget(line);
    layout->addWidget(text);
    ActionRegistry registry;
    registerWorkbenchActions(registry);
    registry.addAllTo(&window);
    QSignalSpy marked(registry.action(actions::labelMarkDev), &QAction::triggered);
    QSignalSpy saved(registry.action(actions::labelSaveNext), &QAction::triggered);

    window.show();
    QApplication::setActiveWindow(&window);
    QVERIFY(QTest::qWaitForWindowActive(&window));

    line->setFocus();
    QTRY_VERIFY(line->hasFocus());
    QTest::keyClicks(line, QStringLiteral("d 1r"));
    QTest::keyClick(line, Qt::Key_Backspace);
    QCOMPARE(line->text(), QStringLiteral("d 1"));

    text->setFocus();
    QTRY_VERIFY(text->hasFocus());
    QTest::keyClicks(text, QStringLiteral("dr"));
    QTest::keyClick(text, Qt::Key_Return);
    QTest::keyClicks(text, QStringLiteral("s"));
    QCOMPARE(text->toPlainText(), QStringLiteral("dr\ns"));

    QCOMPARE(marked.count(), 0);
    QCOMPARE(saved.count(), 0);
}

QTEST_MAIN(TestTextInputShortcutGuard)
#include "tst_textinputshortcutguard.moc"
