#include "modelpanel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGraphicsLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPen>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>

namespace failurespot {

namespace {

const QString kEmptyCell = QStringLiteral("\u2014");

std::optional<double> aurocMetric(const QJsonObject &metrics, const QString &key)
{
    const QJsonValue v = metrics.value(key);
    return v.isDouble() ? std::optional(v.toDouble()) : std::nullopt;
}

QTableWidgetItem *item(const QString &text, Qt::Alignment alignment = Qt::AlignLeft)
{
    auto *cell = new QTableWidgetItem(text);
    cell->setTextAlignment(alignment | Qt::AlignVCenter);
    cell->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return cell;
}

QChart *compactChart()
{
    auto *chart = new QChart;
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->setBackgroundRoundness(0);
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    // Charts do not follow the widget palette; pick the theme that matches it so the curves stay
    // readable in a dark desktop theme.
    const bool dark = QGuiApplication::palette().color(QPalette::Window).lightness() < 128;
    chart->setTheme(dark ? QChart::ChartThemeDark : QChart::ChartThemeLight);
    return chart;
}

// Puts `x` under and `y` left of the plot and measures every series on them.
void attachAxes(QChart *chart, std::initializer_list<QLineSeries *> series, QValueAxis *x, QValueAxis *y)
{
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QLineSeries *s : series) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
}

QChartView *compactView(QChart *chart, QWidget *parent, const QString &objectName, int minimumHeight)
{
    auto *view = new QChartView(chart, parent);
    view->setObjectName(objectName);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(minimumHeight);
    return view;
}

} // namespace

ModelPanel::ModelPanel(QWidget *parent) : QWidget(parent), m_liveTimer(new QTimer(this))
{
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("modelStatus"));
    m_status->setWordWrap(true); // a long reason must wrap, not widen the window
    m_estimates = new QLabel(this);
    m_estimates->setObjectName(QStringLiteral("auditEstimates"));
    m_estimates->setWordWrap(true);
    m_estimates->setTextFormat(Qt::RichText);
    m_estimates->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_estimates->hide();
    m_notice = new QLabel(this);
    m_notice->setObjectName(QStringLiteral("modelNotice"));
    m_notice->setWordWrap(true);
    m_notice->setTextFormat(Qt::PlainText);
    m_notice->setFrameShape(QFrame::StyledPanel);
    m_notice->setMargin(4);
    m_notice->hide();

    m_table = new QTableWidget(0, VersionColumnCount, this);
    m_table->setObjectName(QStringLiteral("versionTable"));
    m_table->setHorizontalHeaderLabels({tr("Version"), tr("Created"), tr("Kind"), tr("Phase"), tr("Labels"),
                                        tr("Timestamp AUROC"), tr("Trajectory AUROC")});
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setAlternatingRowColors(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);

    m_liveTimer->setSingleShot(true);
    m_liveTimer->setInterval(100);
    connect(m_liveTimer, &QTimer::timeout, this, &ModelPanel::flushLiveCurve);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_status);
    layout->addWidget(m_notice);
    layout->addWidget(m_estimates);
    layout->addWidget(m_table, 1);
    QChartView *curve = buildLearningCurve();
    m_axisChoice = new QComboBox(this);
    m_axisChoice->setObjectName(QStringLiteral("curveAxis"));
    m_axisChoice->addItem(tr("x: labels"), int(CurveAxis::Labels));
    m_axisChoice->addItem(tr("x: annotator minutes"), int(CurveAxis::Minutes));
    m_axisChoice->setToolTip(tr("Labels the detector was fine-tuned on, or the annotator time they took "
                                "(recorded per label, else the cost model's prediction)"));
    connect(m_axisChoice, &QComboBox::currentIndexChanged, this,
            [this] { setCurveAxis(CurveAxis(m_axisChoice->currentData().toInt())); });
    auto *axisRow = new QHBoxLayout;
    axisRow->addStretch(1);
    axisRow->addWidget(m_axisChoice);
    layout->addLayout(axisRow);
    layout->addWidget(curve, 2);
    layout->addWidget(buildTrainingBox());
    setTrainingRunning(false, {});
}

QChartView *ModelPanel::buildLearningCurve()
{
    QChart *chart = compactChart();
    chart->setTitle(tr("Learning curve (dashed: the same labels in random order)"));
    m_timestampSeries = new QLineSeries(chart);
    m_timestampSeries->setName(tr("timestamp"));
    m_timestampSeries->setPointsVisible(true);
    m_trajectorySeries = new QLineSeries(chart);
    m_trajectorySeries->setName(tr("trajectory"));
    m_trajectorySeries->setPointsVisible(true);
    m_randomSeries = new QLineSeries(chart);
    m_randomSeries->setName(tr("random, same labels (timestamp)"));
    m_randomSeries->setVisible(false);
    chart->addSeries(m_timestampSeries);
    chart->addSeries(m_trajectorySeries);
    chart->addSeries(m_randomSeries);
    // After addSeries: the chart's theme has given the timestamp curve its colour by now.
    m_randomSeries->setPen(QPen(m_timestampSeries->color(), 1.5, Qt::DashLine));

    m_curveX = new QValueAxis(chart);
    m_curveX->setTitleText(tr("labels"));
    m_curveX->setLabelFormat(QStringLiteral("%d"));
    m_curveX->setRange(0, 10);
    m_curveY = new QValueAxis(chart);
    m_curveY->setTitleText(tr("AUROC (audit)"));
    m_curveY->setRange(0.5, 1.0);
    m_curveY->setLabelFormat(QStringLiteral("%.2f"));
    attachAxes(chart, {m_timestampSeries, m_trajectorySeries, m_randomSeries}, m_curveX, m_curveY);
    return compactView(chart, this, QStringLiteral("learningCurve"), 160);
}

QWidget *ModelPanel::buildTrainingBox()
{
    auto *box = new QGroupBox(tr("Training"), this);
    m_phase = new QLabel(box);
    m_phase->setObjectName(QStringLiteral("trainingPhase"));
    m_validation = new QLabel(box);
    m_validation->setObjectName(QStringLiteral("validationMetric"));
    m_progress = new QProgressBar(box);
    m_progress->setObjectName(QStringLiteral("trainingProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("epoch %v of %m"));

    m_retrain = new QPushButton(tr("Retrain now"), box);
    m_retrain->setObjectName(QStringLiteral("retrainButton"));
    m_cancel = new QPushButton(tr("Cancel"), box);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    connect(m_retrain, &QPushButton::clicked, this, &ModelPanel::retrainRequested);
    connect(m_cancel, &QPushButton::clicked, this, &ModelPanel::cancelRequested);

    QChart *chart = compactChart();
    chart->legend()->hide();
    m_liveSeries = new QLineSeries(chart);
    m_liveSeries->setName(tr("validation"));
    chart->addSeries(m_liveSeries);
    m_liveX = new QValueAxis(chart);
    m_liveX->setLabelFormat(QStringLiteral("%d"));
    m_liveX->setRange(0, 1);
    // Whole epochs only: fixed tick counts would label 0.25 steps as "0 0 0 0 1".
    m_liveX->setTickType(QValueAxis::TicksDynamic);
    m_liveX->setTickAnchor(0);
    m_liveX->setTickInterval(1);
    m_liveY = new QValueAxis(chart);
    m_liveY->setRange(0, 1);
    m_liveY->setLabelFormat(QStringLiteral("%.2f"));
    m_liveY->setTickCount(3);
    attachAxes(chart, {m_liveSeries}, m_liveX, m_liveY);
    QChartView *live = compactView(chart, box, QStringLiteral("validationCurve"), 110);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_validation, 1);
    buttons->addWidget(m_retrain);
    buttons->addWidget(m_cancel);
    auto *layout = new QVBoxLayout(box);
    layout->addWidget(m_phase);
    layout->addWidget(m_progress);
    layout->addLayout(buttons);
    layout->addWidget(live);
    return box;
}

void ModelPanel::setVersions(const std::vector<ModelVersion> &versions, const std::map<qint64, double> &rescored)
{
    m_table->setRowCount(int(versions.size()));
    m_byLabels.timestamp.clear();
    m_byLabels.trajectory.clear();
    m_byMinutes.timestamp.clear();
    m_byMinutes.trajectory.clear();
    for (size_t i = 0; i < versions.size(); ++i) {
        const ModelVersion &v = versions[i];
        const int row = int(i);
        const QJsonValue labels = v.metrics.value(QStringLiteral("labels"));
        const auto timestamp = aurocMetric(v.metrics, QStringLiteral("timestamp_auroc"));
        const auto trajectory = aurocMetric(v.metrics, QStringLiteral("trajectory_auroc"));
        const auto number = [](std::optional<double> x) { return x ? QString::number(*x, 'f', 3) : kEmptyCell; };

        m_table->setItem(row, IdColumn, item(QString::number(v.id), Qt::AlignRight));
        m_table->setItem(row, CreatedColumn,
                         item(v.created.isValid() ? v.created.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                                  : kEmptyCell));
        m_table->setItem(row, KindColumn, item(v.kind));
        m_table->setItem(row, PhaseColumn, item(v.metrics.value(QStringLiteral("phase")).toString()));
        m_table->setItem(row, LabelsColumn, item(labels.isDouble() ? QString::number(labels.toInt()) : kEmptyCell, Qt::AlignRight));
        m_table->setItem(row, TimestampAurocColumn, item(number(timestamp), Qt::AlignRight));
        m_table->setItem(row, TrajectoryAurocColumn, item(number(trajectory), Qt::AlignRight));

        // On today's audit labels where the version could be scored again, else as recorded.
        const auto today = rescored.find(v.id);
        const std::optional<double> curveTimestamp = today != rescored.end() ? std::optional(today->second) : timestamp;
        // A version without a label count (or, on the minutes axis, without its annotator time)
        // has no place on the x axis of the learning curve.
        const QJsonValue seconds = v.metrics.value(QStringLiteral("annotator_seconds"));
        const std::pair<CurvePoints *, std::optional<double>> axes[] = {
            {&m_byLabels, labels.isDouble() ? std::optional(double(labels.toInt())) : std::nullopt},
            {&m_byMinutes, labels.isDouble() && seconds.isDouble() ? std::optional(seconds.toDouble() / 60.0) : std::nullopt}};
        for (const auto &[points, x] : axes) {
            if (!x)
                continue;
            if (curveTimestamp)
                points->timestamp.append(QPointF(*x, *curveTimestamp));
            if (trajectory)
                points->trajectory.append(QPointF(*x, *trajectory));
        }
    }
    const auto byX = [](const QPointF &a, const QPointF &b) { return a.x() < b.x(); };
    for (CurvePoints *points : {&m_byLabels, &m_byMinutes}) {
        std::stable_sort(points->timestamp.begin(), points->timestamp.end(), byX);
        std::stable_sort(points->trajectory.begin(), points->trajectory.end(), byX);
    }
    showCurve();
}

void ModelPanel::setRandomReference(const QList<QPointF> &points, const QString &source, const QList<QPointF> &byMinutes)
{
    m_byLabels.random = points;
    m_byMinutes.random = byMinutes;
    m_randomSource = source;
    showCurve();
}

void ModelPanel::setCurveAxis(CurveAxis axis)
{
    m_axis = axis;
    const int index = m_axisChoice->findData(int(axis));
    if (m_axisChoice->currentIndex() != index)
        m_axisChoice->setCurrentIndex(index); // comes back here once, with the same axis
    showCurve();
}

void ModelPanel::showCurve()
{
    const CurvePoints &points = m_axis == CurveAxis::Labels ? m_byLabels : m_byMinutes;
    m_timestampSeries->replace(points.timestamp);
    m_trajectorySeries->replace(points.trajectory);
    m_randomSeries->replace(points.random);
    // Short: the legend shares a narrow panel. The chart's title says what random drew.
    m_randomSeries->setName(m_randomSource.isEmpty() ? tr("random") : tr("random (%1)").arg(m_randomSource));
    m_randomSeries->setVisible(!points.random.isEmpty());
    m_curveX->setTitleText(m_axis == CurveAxis::Labels ? tr("labels") : tr("annotator minutes"));
    m_curveX->setLabelFormat(m_axis == CurveAxis::Labels ? QStringLiteral("%d") : QStringLiteral("%.0f"));
    fitCurveAxes();
}

void ModelPanel::fitCurveAxes()
{
    double maxX = 10, minY = 0.5;
    for (QLineSeries *s : {m_timestampSeries, m_trajectorySeries, m_randomSeries}) {
        for (const QPointF &p : s->points()) {
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
        }
    }
    m_curveX->setRange(0, maxX);
    m_curveX->applyNiceNumbers();
    // Anything below chance still has to be visible, rounded down to a tenth for tidy ticks.
    const double lowY = std::max(0.0, std::floor(minY * 10.0) / 10.0);
    m_curveY->setRange(lowY, 1.0);
    m_curveY->setTickCount(int(std::lround((1.0 - lowY) * 10.0)) + 1);
}

void ModelPanel::setEstimatesText(const QString &text)
{
    m_estimates->setText(text);
    m_estimates->setVisible(!text.isEmpty());
}

QString ModelPanel::estimatesText() const { return m_estimates->text(); }

void ModelPanel::setStatusText(const QString &text) { m_status->setText(text); }

void ModelPanel::setNotices(const QStringList &notices)
{
    m_notice->setText(notices.join(u'\n'));
    m_notice->setVisible(!notices.isEmpty());
}

QString ModelPanel::noticeText() const { return m_notice->text(); }

void ModelPanel::setTrainingRunning(bool running, const QString &phase)
{
    if (running && !m_running) {
        m_livePoints.clear();
        m_liveSeries->clear();
        m_validation->clear();
        m_progress->setValue(0);
    }
    m_running = running;
    m_retrain->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_progress->setVisible(running);
    if (running)
        m_phase->setText(phase.isEmpty() ? tr("Training\u2026") : tr("Training: %1\u2026").arg(phase));
    else
        m_phase->setText(phase.isEmpty() ? tr("Not training") : phase);
    if (!running)
        flushLiveCurve(); // the final epochs must not wait for a timer that may never matter
}

void ModelPanel::setTrainingProgress(int epoch, int epochs, double validation)
{
    // Phases without epochs (scoring, the random reference) have no validation to show.
    if (epochs <= 0 || !std::isfinite(validation))
        return;
    m_progress->setRange(0, std::max(1, epochs));
    m_progress->setValue(std::clamp(epoch, 0, std::max(1, epochs)));
    // The trainer reports a validation AUROC (in [0, 1]) when it has a validation set and -loss
    // when it has none, as the workbench's loop (audit labels are never used to pick epochs).
    const bool loss = validation < 0.0;
    const double shown = loss ? -validation : validation;
    m_validation->setText(loss ? tr("training loss %1").arg(shown, 0, 'f', 4) : tr("validation %1").arg(shown, 0, 'f', 3));
    if (!m_livePoints.isEmpty() && m_livePoints.constLast().x() >= epoch)
        m_livePoints.removeIf([epoch](const QPointF &p) { return p.x() >= epoch; });
    m_livePoints.append(QPointF(epoch, shown));
    m_liveX->setMax(std::max(1, epochs));
    m_liveX->setTickInterval(std::max(1, epochs / 5));
    if (!m_liveTimer->isActive())
        m_liveTimer->start();
}

void ModelPanel::flushLiveCurve()
{
    m_liveTimer->stop();
    if (m_livePoints.isEmpty())
        return;
    double lo = m_livePoints.constFirst().y(), hi = lo;
    for (const QPointF &p : std::as_const(m_livePoints)) {
        lo = std::min(lo, p.y());
        hi = std::max(hi, p.y());
    }
    const double pad = std::max(0.01, (hi - lo) * 0.1);
    m_liveY->setRange(lo - pad, hi + pad);
    m_liveSeries->replace(m_livePoints);
}

} // namespace failurespot
