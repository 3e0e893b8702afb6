#include "actionregistry.h"
#include "preferencesdialog.h"
#include "shortcutseditor.h"
#include "testsettings.h"
#include "workbenchactions.h"
#include "workbenchsettings.h"

#include "active/auditset.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QKeySequenceEdit>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

using namespace failurespot;

class TestPreferencesDialog : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();

    void clashingProposalDisablesOk_data();
    void clashingProposalDisablesOk();
    void recordingAKeyInTheTableIsAProposal();
    void okRightAfterRecordingKeepsTheKey_data();
    void okRightAfterRecordingKeepsTheKey();
    void resetButtonsRestoreDefaults();
    void okWritesSettingsAndShortcuts();
    void cancelWritesNothing();
    void showsStoredSettings();

private:
    static QPushButton *okButton(PreferencesDialog &dialog);
    std::unique_ptr<ActionRegistry> m_registry;
};

void TestPreferencesDialog::initTestCase()
{
    testing::isolateSettings("tst_preferencesdialog");
}

void TestPreferencesDialog::init()
{
    QSettings().clear();
    m_registry = std::make_unique<ActionRegistry>();
    registerWorkbenchActions(*m_registry);
}

QPushButton *TestPreferencesDialog::okButton(PreferencesDialog &dialog)
{
    return dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
}

void TestPreferencesDialog::clashingProposalDisablesOk_data()
{
    QTest::addColumn<QString>("id");
    QTest::addColumn<QKeySequence>("key");
    QTest::addColumn<QString>("other");

    QTest::newRow("bare letter taken by mark onset")
        << QString::fromLatin1(actions::labelSkip) << QKeySequence(Qt::Key_D) << QString::fromLatin1(actions::labelMarkDev);
    QTest::newRow("Ctrl key taken by retrain")
        << QString::fromLatin1(actions::queueSearch) << QKeySequence(Qt::CTRL | Qt::Key_R)
        << QString::fromLatin1(actions::modelRetrain);
    QTest::newRow("alternative key of save and next")
        << QString::fromLatin1(actions::labelNote) << QKeySequence(Qt::Key_Enter) << QString::fromLatin1(actions::labelSaveNext);
}

void TestPreferencesDialog::clashingProposalDisablesOk()
{
    QFETCH(QString, id);
    QFETCH(QKeySequence, key);
    QFETCH(QString, other);

    PreferencesDialog dialog(m_registry.get());
    QVERIFY(!dialog.hasClash());
    QVERIFY(okButton(dialog)->isEnabled());
    QSignalSpy clashState(dialog.shortcutsEditor(), &ShortcutsEditor::clashStateChanged);

    dialog.proposeShortcut(id, key);
    QVERIFY(dialog.hasClash());
    QVERIFY(!okButton(dialog)->isEnabled());
    QCOMPARE(clashState.count(), 1);
    const QString message = dialog.findChild<QLabel *>(QStringLiteral("clashMessage"))->text();
    QVERIFY2(message.contains(m_registry->action(id)->text()), qPrintable(message));
    QVERIFY2(message.contains(m_registry->action(other)->text()), qPrintable(message));
    // Nothing reaches the registry while the dialog is open.
    QCOMPARE(m_registry->shortcuts(id), m_registry->defaultShortcuts(id));

    // Accepting anyway (Return in a field) must not apply a clashing proposal.
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(m_registry->shortcuts(id), m_registry->defaultShortcuts(id));

    dialog.proposeShortcut(id, QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_F12));
    QVERIFY(!dialog.hasClash());
    QVERIFY(okButton(dialog)->isEnabled());
    QVERIFY(dialog.findChild<QLabel *>(QStringLiteral("clashMessage"))->text().isEmpty());
}

void TestPreferencesDialog::recordingAKeyInTheTableIsAProposal()
{
    PreferencesDialog dialog(m_registry.get());
    dialog.show();
    auto *edit = dialog.findChild<QKeySequenceEdit *>(QStringLiteral("edit:") + QLatin1String(actions::labelSkip));
    QVERIFY(edit);
    QCOMPARE(edit->keySequence(), QKeySequence(Qt::Key_S));
    edit->setFocus();
    edit->clear();
    QTest::keyClick(edit, Qt::Key_R, Qt::ControlModifier);
    QCOMPARE(edit->keySequence(), QKeySequence(Qt::CTRL | Qt::Key_R));
    // The editor finishes a recording a second after the last key.
    QTRY_VERIFY(dialog.hasClash());
    const auto proposal = dialog.shortcutsEditor()->proposal();
    QCOMPARE(proposal.at(QLatin1String(actions::labelSkip)), QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::Key_R)});
    QVERIFY(!okButton(dialog)->isEnabled());
}

void TestPreferencesDialog::okRightAfterRecordingKeepsTheKey_data()
{
    QTest::addColumn<int>("key");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("free key is applied") << int(Qt::Key_F9) << true;
    QTest::newRow("clashing key blocks OK") << int(Qt::Key_D) << false;
}

void TestPreferencesDialog::okRightAfterRecordingKeepsTheKey()
{
    QFETCH(int, key);
    QFETCH(bool, accepted);
    const QString skip = QString::fromLatin1(actions::labelSkip);
    PreferencesDialog dialog(m_registry.get());
    dialog.show();
    auto *edit = dialog.findChild<QKeySequenceEdit *>(QStringLiteral("edit:") + skip);
    edit->setFocus();
    edit->clear();
    QTest::keyClick(edit, Qt::Key(key));
    dialog.accept();
    QCOMPARE(dialog.result(), int(accepted ? QDialog::Accepted : QDialog::Rejected));
    QCOMPARE(m_registry->shortcuts(skip),
             accepted ? QList<QKeySequence>{QKeySequence(key)} : m_registry->defaultShortcuts(skip));
    QCOMPARE(dialog.hasClash(), !accepted);
}

void TestPreferencesDialog::resetButtonsRestoreDefaults()
{
    const QString saveNext = QString::fromLatin1(actions::labelSaveNext);
    const QString skip = QString::fromLatin1(actions::labelSkip);
    PreferencesDialog dialog(m_registry.get());
    dialog.proposeShortcut(saveNext, QKeySequence(Qt::Key_D));
    dialog.proposeShortcut(skip, QKeySequence(Qt::Key_F9));
    QVERIFY(dialog.hasClash());

    dialog.findChild<QPushButton *>(QStringLiteral("reset:") + saveNext)->click();
    QVERIFY(!dialog.hasClash());
    QCOMPARE(dialog.shortcutsEditor()->proposal().at(saveNext), m_registry->defaultShortcuts(saveNext));
    QCOMPARE(dialog.shortcutsEditor()->proposal().at(skip), QList<QKeySequence>{QKeySequence(Qt::Key_F9)});

    dialog.findChild<QPushButton *>(QStringLiteral("resetAllShortcuts"))->click();
    QCOMPARE(dialog.shortcutsEditor()->proposal().at(skip), m_registry->defaultShortcuts(skip));
}

void TestPreferencesDialog::okWritesSettingsAndShortcuts()
{
    const QString skip = QString::fromLatin1(actions::labelSkip);
    QSignalSpy changed(m_registry.get(), &ActionRegistry::shortcutsChanged);
    PreferencesDialog dialog(m_registry.get());
    dialog.proposeShortcut(skip, QKeySequence(Qt::Key_K));
    dialog.findChild<QLineEdit *>(QStringLiteral("annotatorName"))->setText(QStringLiteral("  ada  "));
    dialog.findChild<QCheckBox *>(QStringLiteral("autoRetrain"))->setChecked(false);
    dialog.findChild<QSpinBox *>(QStringLiteral("retrainEvery"))->setValue(9);
    dialog.findChild<QCheckBox *>(QStringLiteral("delayedMark"))->setChecked(true);
    dialog.findChild<QSpinBox *>(QStringLiteral("reactionTimeMs"))->setValue(250);
    dialog.findChild<QDoubleSpinBox *>(QStringLiteral("alpha"))->setValue(0.05);
    dialog.findChild<QDoubleSpinBox *>(QStringLiteral("budgetFraction"))->setValue(0.2);
    auto *audit = dialog.findChild<QSpinBox *>(QStringLiteral("auditShare"));
    QCOMPARE(audit->value(), qRound(100 * kDefaultAuditShare)); // the default, in percent
    QCOMPARE(audit->maximum(), 50);
    audit->setValue(25);
    // The queue order lists auto beside the strategies it chooses among.
    auto *strategy = dialog.findChild<QComboBox *>(QStringLiteral("selectionStrategy"));
    QVERIFY(strategy->findData(QStringLiteral("auto")) >= 0);
    strategy->setCurrentIndex(strategy->findData(QStringLiteral("auto")));
    auto *kind = dialog.findChild<QComboBox *>(QStringLiteral("detectorKind"));
    kind->setCurrentIndex(kind->findData(QStringLiteral("lstm")));
    auto *theme = dialog.findChild<QComboBox *>(QStringLiteral("theme"));
    theme->setCurrentIndex(theme->findData(int(Theme::Dark)));

    okButton(dialog)->click();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));

    QCOMPARE(m_registry->shortcuts(skip), QList<QKeySequence>{QKeySequence(Qt::Key_K)});
    QCOMPARE(changed.count(), 1);
    QVERIFY(QSettings().contains(ActionRegistry::settingsKey(skip)));
    QCOMPARE(WorkbenchSettings::annotatorName().get(), QStringLiteral("ada"));
    QCOMPARE(WorkbenchSettings::autoRetrain().get(), false);
    QCOMPARE(WorkbenchSettings::retrainEvery().get(), 9);
    QCOMPARE(WorkbenchSettings::delayedMark().get(), true);
    QCOMPARE(WorkbenchSettings::reactionTimeMs().get(), 250);
    QCOMPARE(WorkbenchSettings::alpha().get(), 0.05);
    QCOMPARE(WorkbenchSettings::budgetFraction().get(), 0.2);
    QCOMPARE(WorkbenchSettings::auditShare().get(), 0.25);
    QCOMPARE(WorkbenchSettings::selectionStrategy().get(), QStringLiteral("auto"));
    QCOMPARE(WorkbenchSettings::detectorKind().get(), QStringLiteral("lstm"));
    QCOMPARE(WorkbenchSettings::theme().get(), Theme::Dark);
}

void TestPreferencesDialog::cancelWritesNothing()
{
    const QString skip = QString::fromLatin1(actions::labelSkip);
    PreferencesDialog dialog(m_registry.get());
    dialog.proposeShortcut(skip, QKeySequence(Qt::Key_K));
    dialog.findChild<QSpinBox *>(QStringLiteral("retrainEvery"))->setValue(9);
    dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Cancel)->click();
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(m_registry->shortcuts(skip), m_registry->defaultShortcuts(skip));
    QCOMPARE(WorkbenchSettings::retrainEvery().get(), 5);
    QVERIFY(QSettings().allKeys().isEmpty());
}

void TestPreferencesDialog::showsStoredSettings()
{
    WorkbenchSettings::retrainEvery().set(17);
    WorkbenchSettings::autoRetrain().set(false);
    WorkbenchSettings::detectorKind().set(QStringLiteral("lstm"));
    m_registry->setShortcuts(QLatin1String(actions::labelNote), {QKeySequence(Qt::Key_F7)});

    PreferencesDialog dialog(m_registry.get());
    auto *every = dialog.findChild<QSpinBox *>(QStringLiteral("retrainEvery"));
    QCOMPARE(every->value(), 17);
    QVERIFY(!every->isEnabled());
    QCOMPARE(dialog.findChild<QComboBox *>(QStringLiteral("detectorKind"))->currentData().toString(),
             QStringLiteral("lstm"));
    auto *noteEdit = dialog.findChild<QKeySequenceEdit *>(QStringLiteral("edit:") + QLatin1String(actions::labelNote));
    QCOMPARE(noteEdit->keySequence(), QKeySequence(Qt::Key_F7));
}

QTEST_MAIN(TestPreferencesDialog)
#include "tst_preferencesdialog.moc"
