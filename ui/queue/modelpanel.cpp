#include "modelpanel.h"

#include <QChart>
#include <QChartView>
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
#include <optional>

namespace failurespot {

namespace {

const QString kNone = QStringLiteral("\u2014");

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

} // namespace

ModelPanel::ModelPanel(QWidget *parent) : QWidget(parent), m_liveTimer(new QTimer(this))
{
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("modelStatus"));
    m_status->setWordWrap(true); // a long reason must wrap, not widen the window
    m_heldOut = new QLabel(this);
    m_heldOut->setObjectName(QStringLiteral("heldOutDescription"));
    m_heldOut->setWordWrap(true);
    m_heldOut->setForegroundRole(QPalette::PlaceholderText);
    m_heldOut->hide();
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
    layout->addWidget(m_heldOut);
    layout->addWidget(m_table, 1);
    layout->addWidget(buildLearningCurve(), 2);
    layout->addWidget(buildTrainingBox());
    setTrainingRunning(false, {});
}

QChartView *ModelPanel::buildLearningCurve()
{
    QChart *chart = compactChart();
    chart->setTitle(tr("Learning curve"));
    m_timestampSeries = new QLineSeries(chart);
    m_timestampSeries->setName(tr("timestamp AUROC"));
    m_timestampSeries->setPointsVisible(true);
    m_trajectorySeries = new QLineSeries(chart);
    m_trajectorySeries->setName(tr("trajectory AUROC"));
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
    m_curveY->setTitleText(tr("AUROC"));
    m_curveY->setRange(0.5, 1.0);
    m_curveY->setLabelFormat(QStringLiteral("%.2f"));
    chart->addAxis(m_curveX, Qt::AlignBottom);
    chart->addAxis(m_curveY, Qt::AlignLeft);
    for (QLineSeries *s : {m_timestampSeries, m_trajectorySeries, m_randomSeries}) {
        s->attachAxis(m_curveX);
        s->attachAxis(m_curveY);
    }

    auto *view = new QChartView(chart, this);
    view->setObjectName(QStringLiteral("learningCurve"));
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(160);
    return view;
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
    chart->addAxis(m_liveX, Qt::AlignBottom);
    chart->addAxis(m_liveY, Qt::AlignLeft);
    m_liveSeries->attachAxis(m_liveX);
    m_liveSeries->attachAxis(m_liveY);
    auto *live = new QChartView(chart, box);
    live->setObjectName(QStringLiteral("validationCurve"));
    live->setRenderHint(QPainter::Antialiasing);
    live->setMinimumHeight(110);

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

void ModelPanel::setVersions(const std::vector<ModelVersion> &versions)
{
    m_table->setRowCount(int(versions.size()));
    QList<QPointF> timestampPoints, trajectoryPoints;
    for (size_t i = 0; i < versions.size(); ++i) {
        const ModelVersion &v = versions[i];
        const int row = int(i);
        const QJsonValue labels = v.metrics.value(QStringLiteral("labels"));
        const auto timestamp = aurocMetric(v.metrics, QStringLiteral("timestamp_auroc"));
        const auto trajectory = aurocMetric(v.metrics, QStringLiteral("trajectory_auroc"));
        const auto number = [](std::optional<double> x) { return x ? QString::number(*x, 'f', 3) : kNone; };

        m_table->setItem(row, IdColumn, item(QString::number(v.id), Qt::AlignRight));
        m_table->setItem(row, CreatedColumn,
                         item(v.created.isValid() ? v.created.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                                  : kNone));
        m_table->setItem(row, KindColumn, item(v.kind));
        m_table->setItem(row, PhaseColumn, item(v.metrics.value(QStringLiteral("phase")).toString()));
        m_table->setItem(row, LabelsColumn, item(labels.isDouble() ? QString::number(labels.toInt()) : kNone, Qt::AlignRight));
        m_table->setItem(row, TimestampAurocColumn, item(number(timestamp), Qt::AlignRight));
        m_table->setItem(row, TrajectoryAurocColumn, item(number(trajectory), Qt::AlignRight));

        // A version without a label count has no place on the x axis of the learning curve.
        if (!labels.isDouble())
            continue;
        if (timestamp)
            timestampPoints.append(QPointF(labels.toInt(), *timestamp));
        if (trajectory)
            trajectoryPoints.append(QPointF(labels.toInt(), *trajectory));
    }

    const auto byX = [](const QPointF &a, const QPointF &b) { return a.x() < b.x(); };
    std::stable_sort(timestampPoints.begin(), timestampPoints.end(), byX);
    std::stable_sort(trajectoryPoints.begin(), trajectoryPoints.end(), byX);
    m_timestampSeries->replace(timestampPoints);
    m_trajectorySeries->replace(trajectoryPoints);
    fitCurveAxes();
}

void ModelPanel::setRandomReference(const QList<QPointF> &points, const QString &source)
{
    m_randomSeries->replace(points);
    m_randomSeries->setName(source.isEmpty() ? tr("random, same labels (timestamp)")
                                             : tr("random, same labels (timestamp; %1)").arg(source));
    m_randomSeries->setVisible(!points.isEmpty());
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

void ModelPanel::setHeldOutDescription(const QString &text)
{
    m_heldOut->setText(text);
    m_heldOut->setVisible(!text.isEmpty());
}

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
    m_validation->setText(tr("validation %1").arg(validation, 0, 'f', 3));
    if (!m_livePoints.isEmpty() && m_livePoints.constLast().x() >= epoch)
        m_livePoints.removeIf([epoch](const QPointF &p) { return p.x() >= epoch; });
    m_livePoints.append(QPointF(epoch, validation));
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
