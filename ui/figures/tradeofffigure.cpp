#include "figurecanvas.h"
#include "figures.h"

#include <QChart>
#include <QGraphicsScene>
#include <QLegend>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

using namespace figurecanvas;

bool validate(const std::vector<TradeoffSeries> &series, double meanAnnotatedOnset,
              QString *error)
{
    if (series.empty())
        return fail(error, QStringLiteral("tradeoff figure: no series"));
    if (!std::isfinite(meanAnnotatedOnset))
        return fail(error, QStringLiteral("tradeoff figure: mean annotated onset is not finite"));
    for (const TradeoffSeries &s : series) {
        const std::size_t n = s.detectedOnset.size();
        if (n == 0)
            return fail(error, QStringLiteral("tradeoff figure: series '%1' is empty").arg(s.method));
        if (s.balancedAccuracy.size() != n || (!s.alphas.empty() && s.alphas.size() != n))
            return fail(error, QStringLiteral("tradeoff figure: series '%1' has %2 onsets, %3 "
                                              "accuracies and %4 alphas")
                                   .arg(s.method)
                                   .arg(n)
                                   .arg(s.balancedAccuracy.size())
                                   .arg(s.alphas.size()));
        bool anyFinite = false;
        for (std::size_t i = 0; i < n; ++i)
            anyFinite |= std::isfinite(s.detectedOnset[i]) && std::isfinite(s.balancedAccuracy[i]);
        if (!anyFinite)
            return fail(error,
                        QStringLiteral("tradeoff figure: series '%1' has no finite point").arg(s.method));
    }
    return true;
}


} // namespace

bool renderTradeoffFigure(const std::vector<TradeoffSeries> &series, double meanAnnotatedOnset,
                          const QString &title, const QString &pngPath, QString *error)
{
    if (!validate(series, meanAnnotatedOnset, error) || !prepare(error))
        return false;

    double yMin = 1.0, yMax = 0.0;
    std::vector<QList<QPointF>> points(series.size());
    for (std::size_t k = 0; k < series.size(); ++k) {
        const TradeoffSeries &s = series[k];
        for (std::size_t i = 0; i < s.detectedOnset.size(); ++i) {
            const double x = s.detectedOnset[i], y = s.balancedAccuracy[i];
            // A level at which nothing was detected has no onset; it is a gap, not a point.
            if (!std::isfinite(x) || !std::isfinite(y))
                continue;
            points[k].append({x, y});
            yMin = std::min(yMin, y);
            yMax = std::max(yMax, y);
        }
    }
    // Snap the accuracy range to tenths with some headroom, so ticks read 0.5, 0.6, ... and no
    // marker sits on the frame.
    yMin = std::clamp(std::floor((yMin - 0.02) * 10.0) / 10.0, 0.0, 1.0);
    yMax = std::clamp(std::ceil((yMax + 0.02) * 10.0) / 10.0, 0.0, 1.0);
    if (yMax <= yMin)
        yMax = std::min(1.0, yMin + 0.1);
    const double xMax = std::max(1.0, std::ceil(meanAnnotatedOnset * 10.0) / 10.0);

    QGraphicsScene scene;
    QChart *chart = newChart(title);
    auto *xAxis = newValueAxis(QStringLiteral("Mean normalised detected onset"), 0.0, xMax,
                               QStringLiteral("%.1f"), qRound(xMax * 10.0) + 1);
    auto *yAxis = newValueAxis(QStringLiteral("Timestamp balanced accuracy"), yMin, yMax,
                               QStringLiteral("%.1f"), qRound((yMax - yMin) * 10.0) + 1);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);

    for (std::size_t k = 0; k < series.size(); ++k) {
        auto *line = new QLineSeries;
        line->setName(series[k].method);
        const QColor colour = methodColor(static_cast<int>(k));
        line->setPen(QPen(colour, 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        line->setColor(colour);
        line->setPointsVisible(true);
        line->setMarkerSize(9.0);
        line->replace(points[k]);
        attach(chart, line, xAxis, yAxis);
    }
    QLineSeries *onset = newVerticalLine(
        QStringLiteral("Mean annotated onset"), meanAnnotatedOnset, yMin, yMax,
        QPen(kGroundTruthBlue, 3.0, Qt::DashLine, Qt::FlatCap));
    attach(chart, onset, xAxis, yAxis);
    styleLegend(chart);

    const QSizeF size = kFigureSize;
    layOut(scene, chart, QRectF(QPointF(0, 0), size));
    return saveScene(scene, size, pngPath, error);
}

} // namespace failurespot
