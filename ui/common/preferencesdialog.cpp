#include "preferencesdialog.h"

#include "active/selection.h"
#include "active/auditset.h"

#include "shortcutseditor.h"
#include "workbenchsettings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

template <typename W>
W *named(W *widget, const char *name)
{
    widget->setObjectName(QLatin1String(name));
    return widget;
}

} // namespace

PreferencesDialog::PreferencesDialog(ActionRegistry *registry, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    auto *tabs = named(new QTabWidget(this), "tabs");
    m_shortcuts = named(new ShortcutsEditor(registry, tabs), "shortcutsEditor");
    tabs->addTab(m_shortcuts, tr("Shortcuts"));
    tabs->addTab(createLabelingPage(), tr("Labeling"));
    tabs->addTab(createAppearancePage(), tr("Appearance"));

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &PreferencesDialog::reject);
    connect(m_shortcuts, &ShortcutsEditor::clashStateChanged, this, &PreferencesDialog::updateOkButton);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(tabs);
    layout->addWidget(m_buttons);
    resize(720, 560);

    loadSettings();
    updateOkButton();
}

void PreferencesDialog::proposeShortcut(const QString &id, const QKeySequence &key)
{
    m_shortcuts->proposeShortcut(id, key);
}

bool PreferencesDialog::hasClash() const
{
    return m_shortcuts->hasClash();
}

void PreferencesDialog::accept()
{
    m_shortcuts->commitPendingEdits();
    // Return in a field can reach accept() even while OK is disabled.
    if (hasClash()) {
        return;
    }
    saveSettings();
    m_shortcuts->apply();
    QDialog::accept();
}

QWidget *PreferencesDialog::createLabelingPage()
{
    auto *page = new QWidget(this);
    m_annotatorName = named(new QLineEdit(page), "annotatorName");
    m_annotatorName->setPlaceholderText(WorkbenchSettings::defaultAnnotatorName());

    m_autoRetrain = named(new QCheckBox(tr("Retrain the detector automatically"), page), "autoRetrain");
    m_retrainEvery = named(new QSpinBox(page), "retrainEvery");
    m_retrainEvery->setRange(1, 1000);
    m_retrainEvery->setSuffix(tr(" labels"));
    connect(m_autoRetrain, &QCheckBox::toggled, m_retrainEvery, &QWidget::setEnabled);

    m_delayedMark = named(new QCheckBox(tr("Compensate reaction time for marks made during playback"), page),
                          "delayedMark");
    m_reactionTimeMs = named(new QSpinBox(page), "reactionTimeMs");
    m_reactionTimeMs->setRange(0, 3000);
    m_reactionTimeMs->setSingleStep(50);
    m_reactionTimeMs->setSuffix(tr(" ms"));
    connect(m_delayedMark, &QCheckBox::toggled, m_reactionTimeMs, &QWidget::setEnabled);
    m_leaseMinutes = named(new QSpinBox(page), "leaseMinutes");
    m_leaseMinutes->setRange(1, 24 * 60);
    m_leaseMinutes->setSuffix(tr(" min"));
    m_leaseMinutes->setToolTip(tr("Team mode: how long a trajectory you opened stays reserved for you without work on it"));

    m_alpha = named(new QDoubleSpinBox(page), "alpha");
    m_alpha->setRange(0.001, 0.5);
    m_alpha->setDecimals(3);
    m_alpha->setSingleStep(0.01);
    m_alpha->setToolTip(tr("Miscoverage level of the conformal band: lower means fewer false alarms"));

    m_budgetFraction = named(new QDoubleSpinBox(page), "budgetFraction");
    m_budgetFraction->setRange(0.01, 1.0);
    m_budgetFraction->setDecimals(2);
    m_budgetFraction->setSingleStep(0.05);
    m_budgetFraction->setToolTip(tr("Share of the trajectories you intend to label"));

    m_detectorKind = named(new QComboBox(page), "detectorKind");
    m_detectorKind->addItem(tr("MLP (per frame)"), QStringLiteral("mlp"));
    m_detectorKind->addItem(tr("LSTM (sequence)"), QStringLiteral("lstm"));

    m_strategy = named(new QComboBox(page), "selectionStrategy");
    for (SelectionStrategy s : allStrategies()) {
        const QString name = strategyName(s);
        m_strategy->addItem(s == defaultStrategy() ? tr("%1 (default: the measured winner)").arg(name) : name, name);
        m_strategy->setItemData(m_strategy->count() - 1, strategyDescription(s), Qt::ToolTipRole);
    }
    m_strategy->setToolTip(tr("How the queue orders the unlabeled trajectories (docs/results.md, \"Label efficiency\")"));

    m_auditShare = named(new QSpinBox(page), "auditShare");
    m_auditShare->setRange(0, int(std::lround(100 * kMaximumAuditShare)));
    m_auditShare->setSuffix(tr(" %"));
    m_auditShare->setToolTip(tr("Share of every round drawn at random and marked audit: those labels are never trained on "
                                "and give the Model tab's estimates. Takes effect at the next retrain."));

    auto *form = new QFormLayout(page);
    form->addRow(tr("Annotator name:"), m_annotatorName);
    form->addRow(m_autoRetrain);
    form->addRow(tr("Retrain every:"), m_retrainEvery);
    form->addRow(m_delayedMark);
    form->addRow(tr("Reaction time:"), m_reactionTimeMs);
    form->addRow(tr("Team lease:"), m_leaseMinutes);
    form->addRow(tr("Alpha:"), m_alpha);
    form->addRow(tr("Labeling budget:"), m_budgetFraction);
    form->addRow(tr("Detector:"), m_detectorKind);
    form->addRow(tr("Queue order:"), m_strategy);
    form->addRow(tr("Audit share:"), m_auditShare);
    return page;
}

QWidget *PreferencesDialog::createAppearancePage()
{
    auto *page = new QWidget(this);
    m_theme = named(new QComboBox(page), "theme");
    m_theme->addItem(tr("Follow the system"), int(Theme::System));
    m_theme->addItem(tr("Light"), int(Theme::Light));
    m_theme->addItem(tr("Dark"), int(Theme::Dark));
    auto *form = new QFormLayout(page);
    form->addRow(tr("Theme:"), m_theme);
    return page;
}

void PreferencesDialog::loadSettings()
{
    const QString name = WorkbenchSettings::annotatorName().get();
    m_annotatorName->setText(name);
    m_autoRetrain->setChecked(WorkbenchSettings::autoRetrain().get());
    m_retrainEvery->setValue(WorkbenchSettings::retrainEvery().get());
    m_retrainEvery->setEnabled(m_autoRetrain->isChecked());
    m_delayedMark->setChecked(WorkbenchSettings::delayedMark().get());
    m_reactionTimeMs->setValue(WorkbenchSettings::reactionTimeMs().get());
    m_reactionTimeMs->setEnabled(m_delayedMark->isChecked());
    m_leaseMinutes->setValue(WorkbenchSettings::leaseMinutes().get());
    m_alpha->setValue(WorkbenchSettings::alpha().get());
    m_budgetFraction->setValue(WorkbenchSettings::budgetFraction().get());
    const int kind = m_detectorKind->findData(WorkbenchSettings::detectorKind().get());
    m_detectorKind->setCurrentIndex(kind < 0 ? 0 : kind);
    const int strategy = m_strategy->findData(WorkbenchSettings::selectionStrategy().get());
    m_strategy->setCurrentIndex(strategy < 0 ? m_strategy->findData(strategyName(defaultStrategy())) : strategy);
    m_auditShare->setValue(int(std::lround(100 * std::clamp(WorkbenchSettings::auditShare().get(), 0.0, kMaximumAuditShare))));
    const int theme = m_theme->findData(int(WorkbenchSettings::theme().get()));
    m_theme->setCurrentIndex(theme < 0 ? 0 : theme);
}

void PreferencesDialog::saveSettings() const
{
    const QString name = m_annotatorName->text().trimmed();
    // An emptied field means "back to the default", not an anonymous annotator.
    if (name.isEmpty()) {
        WorkbenchSettings::annotatorName().reset();
    } else {
        WorkbenchSettings::annotatorName().set(name);
    }
    WorkbenchSettings::autoRetrain().set(m_autoRetrain->isChecked());
    WorkbenchSettings::retrainEvery().set(m_retrainEvery->value());
    WorkbenchSettings::delayedMark().set(m_delayedMark->isChecked());
    WorkbenchSettings::reactionTimeMs().set(m_reactionTimeMs->value());
    WorkbenchSettings::leaseMinutes().set(m_leaseMinutes->value());
    WorkbenchSettings::alpha().set(m_alpha->value());
    WorkbenchSettings::budgetFraction().set(m_budgetFraction->value());
    WorkbenchSettings::detectorKind().set(m_detectorKind->currentData().toString());
    WorkbenchSettings::selectionStrategy().set(m_strategy->currentData().toString());
    WorkbenchSettings::auditShare().set(m_auditShare->value() / 100.0);
    WorkbenchSettings::theme().set(static_cast<Theme>(m_theme->currentData().toInt()));
}

void PreferencesDialog::updateOkButton()
{
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(!hasClash());
}

} // namespace failurespot
