#include "featurespanel.h"

#include "colourscalebar.h"
#include "componentplotview.h"
#include "featurecolours.h"
#include "featureheatmapview.h"
#include "featuretext.h"

#include "data/featureoverview.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// The heatmap's colours end at 2.5 standard deviations: a fixed scale, so a colour means the
// same in every trajectory, and wide enough that most cells are not saturated.
constexpr double kHeatmapLimit = 2.5;
constexpr int kLineComponents = 3;
// Qt Charts draws a chart's background this far inside its view.
constexpr int kCardInset = 9;

} // namespace

FeaturesPanel::FeaturesPanel(QWidget *parent)
    : QWidget(parent)
{
    // A card on the chart's background colour, inset as the chart's background sits in its
    // view, so the two read as sibling instruments on one time axis.
    auto *card = new QWidget(this);
    card->setBackgroundRole(QPalette::Base);
    card->setAutoFillBackground(true);

    auto *title = new QLabel(tr("<b>Features</b>"), card);
    m_description = new QLabel(card);
    m_description->setObjectName(QStringLiteral("featuresDescription"));
    m_description->setTextFormat(Qt::PlainText);
    m_description->setForegroundRole(QPalette::PlaceholderText);
    // Ignored: a long description is elided to the panel's width instead of widening it.
    m_description->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_description->installEventFilter(this);
    m_scale = new ColourScaleBar(card);
    m_scale->setLimit(kHeatmapLimit);

    m_heatmap = new FeatureHeatmapView(card);
    m_heatmap->setObjectName(QStringLiteral("featureHeatmap"));
    m_plot = new ComponentPlotView(card);
    m_plot->setObjectName(QStringLiteral("componentPlot"));

    m_readout = new QLabel(card);
    m_readout->setObjectName(QStringLiteral("featuresReadout"));
    m_readout->setTextFormat(Qt::RichText);
    // The signal's legend entry is its chooser: a dashed swatch, the combo with its name, and
    // its value at the cursor, right after the components' values.
    m_signalSwatch = new QLabel(card);
    m_signalSwatch->setTextFormat(Qt::RichText);
    m_signalCombo = new QComboBox(card);
    m_signalCombo->setObjectName(QStringLiteral("signalCombo"));
    m_signalCombo->setToolTip(tr("A named signal of the rollout, drawn dashed with the components"));
    // No focus, like the transport's controls: the keys stay with the window's shortcuts.
    m_signalCombo->setFocusPolicy(Qt::NoFocus);
    m_signalCombo->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    connect(m_signalCombo, &QComboBox::activated, this, [this](int index) {
        setSignalName(m_signalCombo->itemData(index).toString());
    });
    m_signalValue = new QLabel(card);
    m_signalValue->setObjectName(QStringLiteral("signalValue"));
    m_signalValue->setTextFormat(Qt::PlainText);
    QFont bold = m_signalValue->font();
    bold.setBold(true);
    m_signalValue->setFont(bold);
    // The header says what is drawn and keys the heatmap's colours; the row between the two
    // strips is the line plot's legend, with the values at the cursor.
    auto *header = new QHBoxLayout;
    header->setContentsMargins(8, 4, 8, 0);
    header->addWidget(title);
    header->addWidget(m_description, 1);
    header->addSpacing(8);
    header->addWidget(m_scale);
    auto *legend = new QHBoxLayout;
    legend->setContentsMargins(8, 0, 8, 0);
    legend->setSpacing(4);
    legend->addWidget(m_readout);
    legend->addSpacing(8);
    legend->addWidget(m_signalSwatch);
    legend->addWidget(m_signalCombo);
    legend->addWidget(m_signalValue);
    legend->addStretch(1);

    auto *layout = new QVBoxLayout(card);
    // No side margins: the strips span the card, and their plot columns are the score chart's.
    layout->setContentsMargins(0, 0, 0, 2);
    layout->setSpacing(2);
    layout->addLayout(header);
    layout->addWidget(m_heatmap, 2);
    layout->addLayout(legend);
    layout->addWidget(m_plot, 3);
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(kCardInset, kCardInset / 2, kCardInset, kCardInset / 2);
    outer->addWidget(card);

    for (TimeStripView *view : strips()) {
        connect(view, &TimeStripView::seekRequested, this, &FeaturesPanel::seekRequested);
        connect(view, &TimeStripView::zoomRequested, this, &FeaturesPanel::zoomRequested);
        connect(view, &TimeStripView::panRequested, this, &FeaturesPanel::panRequested);
        connect(view, &TimeStripView::zoomResetRequested, this, &FeaturesPanel::zoomResetRequested);
    }
    fillSignalCombo();
    setLoading(0, 0);
}

FeaturesPanel::~FeaturesPanel() = default;

std::array<TimeStripView *, 2> FeaturesPanel::strips() const
{
    return {m_heatmap, m_plot};
}

void FeaturesPanel::setFeatureSource(const QStringList &fields)
{
    m_fields = fields;
    refresh();
}

void FeaturesPanel::setLoading(int done, int total)
{
    m_loading = true;
    m_overview.reset();
    m_description->clear();
    showMessage(total > 0 ? tr("Fitting this dataset's principal components… (%1 of %2 trajectories read)").arg(done).arg(total)
                          : tr("Fitting this dataset's principal components…"));
}

void FeaturesPanel::setFailed(const QString &message)
{
    m_loading = false;
    m_overview.reset();
    m_description->clear();
    showMessage(tr("No features view: %1").arg(message));
}

void FeaturesPanel::setOverview(std::shared_ptr<const FeatureOverview> overview)
{
    m_loading = false;
    m_overview = std::move(overview);
    fillSignalCombo();
    refresh();
}

void FeaturesPanel::showTrajectory(int index)
{
    m_index = index;
    m_playhead = 0.0;
    m_range.reset();
    refresh();
}

bool FeaturesPanel::hasTrack() const
{
    return m_overview && m_index >= 0 && m_index < int(m_overview->tracks.size()) && m_overview->tracks[size_t(m_index)].problem.isEmpty()
           && m_heatmap->message().isEmpty();
}

void FeaturesPanel::showMessage(const QString &message)
{
    // Said once, where the heatmap would be; the plot below stays empty.
    m_heatmap->setMessage(message);
    m_plot->setMessage(QString());
    m_plot->setLength(0);
    m_heatmap->clearValues();
    m_plot->clearLines();
    m_readout->clear();
    m_signalValue->clear();
}

QString FeaturesPanel::description() const
{
    return m_overview ? featuretext::description(*m_overview, m_fields) : QString();
}

void FeaturesPanel::refresh()
{
    if (m_loading || !m_overview)
        return;
    const QString text = description();
    m_description->setToolTip(featuretext::explanation(*m_overview, m_fields));
    m_description->setText(m_description->fontMetrics().elidedText(text, Qt::ElideRight, m_description->width()));
    if (m_index < 0 || m_index >= int(m_overview->tracks.size())) {
        showMessage(tr("No trajectory selected"));
        return;
    }
    const FeatureTrack &track = m_overview->tracks[size_t(m_index)];
    if (!track.problem.isEmpty()) {
        showMessage(tr("No features for this trajectory: %1").arg(track.problem));
        return;
    }
    const PrincipalComponents &pc = m_overview->components;
    QStringList labels, details;
    for (int j = 0; j < pc.count(); ++j) {
        labels << tr("PC%1").arg(j + 1);
        details << tr("PC%1 explains %2 % of the dataset's variance").arg(j + 1).arg(100.0 * pc.explained(j), 0, 'f', 1);
    }
    for (TimeStripView *view : strips()) {
        view->setLength(track.length());
        if (m_range)
            view->setVisibleRange(m_range->first, m_range->second);
        view->setMessage({});
        view->setPlayhead(m_playhead);
    }
    m_heatmap->setValues(track.components, labels, details, kHeatmapLimit);
    updateLines();
}

void FeaturesPanel::updateLines()
{
    if (!hasTrack())
        return;
    const FeatureTrack &track = m_overview->tracks[size_t(m_index)];
    const bool dark = featurecolours::isDark(palette());
    std::vector<ComponentPlotView::Line> lines;
    for (int j = 0; j < std::min(kLineComponents, int(track.components.cols())); ++j)
        lines.push_back({tr("PC%1").arg(j + 1), track.components.col(j), featurecolours::componentPen(j, dark)});
    const int s = int(m_overview->signalNames.indexOf(signalName()));
    if (s >= 0 && track.signalScores[size_t(s)].size() > 0)
        lines.push_back({m_overview->signalNames[s], track.signalScores[size_t(s)], featurecolours::signalPen(dark)});
    m_plot->setLines(std::move(lines), m_overview->lineLimit);
    m_signalSwatch->setText(featuretext::swatch(featurecolours::signalPen(dark)));
    updateReadout();
}

void FeaturesPanel::updateReadout()
{
    if (!hasTrack()) {
        m_readout->clear();
        m_signalValue->clear();
        return;
    }
    const FeatureTrack &track = m_overview->tracks[size_t(m_index)];
    const int t = std::clamp(int(std::lround(m_playhead)), 0, track.length() - 1);
    m_readout->setText(featuretext::readout(*m_overview, track, m_plot->lines(), t));
    m_signalValue->setText(featuretext::signalValue(track, int(m_overview->signalNames.indexOf(signalName())), t));
}

bool FeaturesPanel::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_description && event->type() == QEvent::Resize && m_overview)
        m_description->setText(m_description->fontMetrics().elidedText(description(), Qt::ElideRight, m_description->width()));
    return QWidget::eventFilter(watched, event);
}

void FeaturesPanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    // The pens and the readout's swatches are the theme's.
    if (event->type() == QEvent::PaletteChange)
        updateLines();
}

QString FeaturesPanel::readout() const
{
    return m_readout->text();
}

QString FeaturesPanel::signalValue() const
{
    return m_signalValue->text();
}

void FeaturesPanel::setPlayhead(double t)
{
    m_playhead = t;
    m_heatmap->setPlayhead(t);
    m_plot->setPlayhead(t);
    updateReadout();
}

void FeaturesPanel::setVisibleRange(double from, double to)
{
    m_range = std::make_pair(from, to);
    m_heatmap->setVisibleRange(from, to);
    m_plot->setVisibleRange(from, to);
}

void FeaturesPanel::setPlotColumns(int left, int right)
{
    for (TimeStripView *view : strips())
        view->setPlotColumns(view->mapFrom(this, QPoint(left, 0)).x(), view->mapFrom(this, QPoint(right, 0)).x());
}

void FeaturesPanel::setTimeTicks(const QList<double> &ticks)
{
    m_plot->setTimeTicks(ticks);
}

QString FeaturesPanel::signalName() const
{
    return m_signalCombo->currentData().toString();
}

void FeaturesPanel::setSignalName(const QString &name)
{
    const int index = m_signalCombo->findData(name);
    if (index < 0)
        return;
    m_preferredSignal = name;
    m_signalChosen = true;
    m_signalCombo->setCurrentIndex(index);
    updateLines();
}

void FeaturesPanel::nextSignal()
{
    if (m_signalCombo->count() > 1)
        setSignalName(m_signalCombo->itemData((m_signalCombo->currentIndex() + 1) % m_signalCombo->count()).toString());
}

void FeaturesPanel::fillSignalCombo()
{
    const QStringList names = m_overview ? m_overview->signalNames : QStringList();
    m_signalCombo->clear();
    m_signalCombo->addItem(tr("none"), QString());
    for (const QString &name : names)
        m_signalCombo->addItem(name, name);
    // The annotator's choice holds across trajectories and datasets that have it; otherwise
    // the first signal, since a view without one hides what the file records.
    const QString wanted = m_signalChosen && (m_preferredSignal.isEmpty() || names.contains(m_preferredSignal)) ? m_preferredSignal
                                                                                                             : names.value(0);
    m_signalCombo->setCurrentIndex(std::max(0, m_signalCombo->findData(wanted)));
    const bool any = !names.isEmpty();
    for (QWidget *w : std::initializer_list<QWidget *>{m_signalSwatch, m_signalCombo, m_signalValue})
        w->setVisible(any);
}

} // namespace failurespot
