#pragma once

#include <QDialog>
#include <QKeySequence>
#include <QString>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace failurespot {

class ActionRegistry;
class ShortcutsEditor;

// Shortcuts, labeling and appearance preferences. OK writes the settings and the registry's
// shortcuts and nothing else: the caller re-reads WorkbenchSettings (and applies the theme)
// after exec() returns Accepted.
class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(ActionRegistry *registry, QWidget *parent = nullptr);

    void proposeShortcut(const QString &id, const QKeySequence &key);
    bool hasClash() const;
    ShortcutsEditor *shortcutsEditor() const { return m_shortcuts; }

    void accept() override;

private:
    QWidget *createLabelingPage();
    QWidget *createAppearancePage();
    void loadSettings();
    void saveSettings() const;
    void updateOkButton();

    ShortcutsEditor *m_shortcuts = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    QLineEdit *m_annotatorName = nullptr;
    QCheckBox *m_autoRetrain = nullptr;
    QSpinBox *m_retrainEvery = nullptr;
    QCheckBox *m_delayedMark = nullptr;
    QSpinBox *m_reactionTimeMs = nullptr;
    QSpinBox *m_leaseMinutes = nullptr;
    QDoubleSpinBox *m_alpha = nullptr;
    QDoubleSpinBox *m_budgetFraction = nullptr;
    QComboBox *m_detectorKind = nullptr;
    QComboBox *m_strategy = nullptr;
    QSpinBox *m_auditShare = nullptr; // percent
    QComboBox *m_theme = nullptr;
};

} // namespace failurespot
