#include "figurecanvas.h"
#include "figures.h"

#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsEllipseItem>
#include <QGraphicsScene>
#include <QLegend>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

using namespace figurecanvas;

bool validate(const std::vector<ScoreCurve> &curves, QString *error)
{
    if (curves.empty())
        return fail(error, QStringLiteral("score curves: no curves"));
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const ScoreCurve &c = curves[k];
        const QString name = c.title.isEmpty() ? QString::number(k) : c.title;
        const int n = static_cast<int>(c.scores.size());
        if (n == 0)
            return fail(error, QStringLiteral("score curves: curve '%1' has no scores").arg(name));
        if (c.band.size() != c.scores.size())
            return fail(error, QStringLiteral("score curves: curve '%1' has %2 scores but %3 band "
                                              "values")
                                   .arg(name)
                                   .arg(n)
                                   .arg(c.band.size()));
        if (!allFinite(c.scores) || !allFinite(c.band))
            return fail(error,
                        QStringLiteral("score curves: curve '%1' has non-finite values").arg(name));
        if (c.detectedOnset < -1 || c.detectedOnset >= n || c.annotatedOnset < -1
            || c.annotatedOnset >= n)
            return fail(error,
                        QStringLiteral("score curves: curve '%1' has an onset outside 0..%2")
                            .arg(name)
                            .arg(n - 1));
    }
    return true;
}

QPen scorePen() { return QPen(kScoreBlue, 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin); }
QPen bandPen()
{
    QPen dotted(Qt::black, 3.0, Qt::CustomDashLine, Qt::RoundCap);
    // Round dots with gaps of two widths: Qt::DotLine's dots merge into a thin line at this width.
    dotted.setDashPattern({0.01, 2.0});
    return dotted;
}
QPen detectedPen() { return QPen(kDetectRed, 3.5); }
QPen annotatedPen() { return QPen(Qt::black, 2.5, Qt::DashLine, Qt::FlatCap); }
constexpr double kDetectedMarker = 20.0;

// "Nice" tick step (1, 2 or 5 times a power of ten) giving about five intervals.
double tickStep(double range)
{
    const double raw = range / 5.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= raw)
            return m * power;
    return 10.0 * power;
}

QList<QPointF> toPoints(const std::vector<double> &values)
{
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(values.size()));
    for (std::size_t t = 0; t < values.size(); ++t)
        points.append({static_cast<double>(t), values[t]});
    return points;
}

QChart *newCurveChart(const ScoreCurve &c)
{
    const double last = std::max(1.0, static_cast<double>(c.scores.size() - 1));
    // Probability scores are shown on [0, 1] (a band far above 1 is drawn clipped at the top, as
    // no probability can reach it); other scores get an axis that fits them.
    double yMax = 1.0;
    yMax = std::max(yMax, *std::max_element(c.scores.begin(), c.scores.end()));
    if (yMax > 1.0)
        yMax = std::max(yMax, *std::max_element(c.band.begin(), c.band.end()));
    yMax = std::ceil(yMax * 10.0) / 10.0;

    QChart *chart = newChart(c.title);
    chart->setTitleFont(font(Text::AxisTitle));
    auto *xAxis = newValueAxis(QStringLiteral("Timestep"), 0.0, last, QStringLiteral("%d"), 6);
    // Ticks on round timesteps, while the axis still ends at the last step so the curve fills it.
    xAxis->setTickType(QValueAxis::TicksDynamic);
    xAxis->setTickAnchor(0.0);
    xAxis->setTickInterval(tickStep(last));
    auto *yAxis = newValueAxis(QStringLiteral("Failure score"), 0.0, yMax, QStringLiteral("%.1f"),
                               6);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);

    auto *score = new QLineSeries;
    score->setName(QStringLiteral("Score p\u209c"));
    score->setPen(scorePen());
    score->replace(toPoints(c.scores));
    attach(chart, score, xAxis, yAxis);

    auto *band = new QLineSeries;
    band->setName(QStringLiteral("Threshold b\u03b1(t)"));
    band->setPen(bandPen());
    band->replace(toPoints(c.band));
    attach(chart, band, xAxis, yAxis);

    if (c.detectedOnset >= 0) {
        auto *detected = new QScatterSeries;
        detected->setName(QStringLiteral("Detected onset"));
        detected->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        detected->setMarkerSize(kDetectedMarker);
        detected->setBrush(Qt::NoBrush);
        detected->setPen(detectedPen());
        const auto t = static_cast<std::size_t>(c.detectedOnset);
        detected->replace(QList<QPointF>{{static_cast<double>(t), c.scores[t]}});
        attach(chart, detected, xAxis, yAxis);
    }
    if (c.annotatedOnset >= 0) {
        attach(chart,
               newVerticalLine(QStringLiteral("Annotated onset"), c.annotatedOnset, 0.0, yMax,
                               annotatedPen()),
               xAxis, yAxis);
    }
    // One legend for the whole grid (addSharedLegend): per-panel legends are elided at this width.
    chart->legend()->setVisible(false);
    return chart;
}

void addSharedLegend(QGraphicsScene &scene, const QRectF &strip, bool anyDetected,
                     bool anyAnnotated)
{
    struct Entry { QString label; QPen pen; bool circle; bool vertical; };
    std::vector<Entry> entries{{QStringLiteral("Failure score p\u209c"), scorePen(), false, false},
                               {QStringLiteral("Conformal threshold b\u03b1(t)"), bandPen(), false,
                                false}};
    if (anyDetected)
        entries.push_back({QStringLiteral("Detected onset"), detectedPen(), true, false});
    if (anyAnnotated)
        entries.push_back({QStringLiteral("Annotated onset"), annotatedPen(), false, true});

    const QFont legendFont = font(Text::Legend);
    const QFontMetricsF metrics(legendFont);
    constexpr double sample = 44.0, gap = 10.0, spacing = 36.0;
    double total = 0.0;
    for (const Entry &e : entries)
        total += sample + gap + metrics.horizontalAdvance(e.label) + spacing;
    total -= spacing;
    double x = strip.center().x() - total / 2.0;
    const double y = strip.center().y();
    for (const Entry &e : entries) {
        if (e.circle) {
            const double r = kDetectedMarker / 2.0;
            scene.addEllipse(x + sample / 2.0 - r, y - r, 2 * r, 2 * r, e.pen, Qt::NoBrush);
        } else if (e.vertical) {
            scene.addLine(x + sample / 2.0, y - 14.0, x + sample / 2.0, y + 14.0, e.pen);
        } else {
            scene.addLine(x, y, x + sample, y, e.pen);
        }
        x += sample + gap;
        auto *text = scene.addSimpleText(e.label, legendFont);
        text->setPos(x, y - text->boundingRect().height() / 2.0);
        x += metrics.horizontalAdvance(e.label) + spacing;
    }
}

} // namespace

bool renderScoreCurves(const std::vector<ScoreCurve> &curves, const QString &pngPath,
                       QString *error)
{
    if (!validate(curves, error) || !prepare(error))
        return false;

    const QSizeF size = scoreCurvesFigureSize(static_cast<int>(curves.size()));
    const int rows = (static_cast<int>(curves.size()) + 1) / 2;
    const QSizeF cell(size.width() / 2.0, (size.height() - kScoreLegendHeight) / rows);
    // One scene holds the whole grid, so the panels share one image and one render pass.
    QGraphicsScene scene;
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const QPointF origin((k % 2) * cell.width(), static_cast<double>(k / 2) * cell.height());
        layOut(scene, newCurveChart(curves[k]), QRectF(origin, cell));
    }
    const auto has = [&curves](int ScoreCurve::*onset) {
        return std::any_of(curves.begin(), curves.end(),
                           [onset](const ScoreCurve &c) { return c.*onset >= 0; });
    };
    addSharedLegend(scene,
                    QRectF(0.0, size.height() - kScoreLegendHeight, size.width(),
                           kScoreLegendHeight),
                    has(&ScoreCurve::detectedOnset), has(&ScoreCurve::annotatedOnset));
    return saveScene(scene, size, pngPath, error);
}

} // namespace failurespot
