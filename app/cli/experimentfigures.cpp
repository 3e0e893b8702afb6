#include "experimentfigures.h"

#include "experiment/experimentmethods.h"
#include "figures.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <map>

namespace failurespot::cli {

namespace {

double mean(const QJsonValue &v)
{
    const QJsonValue m = v.toObject().value(QStringLiteral("mean"));
    return m.isDouble() ? m.toDouble() : std::nan("");
}

std::vector<ScoreCurve> exampleCurves(const QString &dir, const QString &dataset)
{
    std::vector<ScoreCurve> curves;
    QFile cellFile(QDir(dir).filePath(QStringLiteral("cells/%1/failurespot-mlp/seed0.json").arg(dataset)));
    QFile scoreFile(QDir(dir).filePath(QStringLiteral("scores/%1/failurespot-mlp/seed0.csv").arg(dataset)));
    if (!cellFile.open(QIODevice::ReadOnly) || !scoreFile.open(QIODevice::ReadOnly | QIODevice::Text))
        return curves;
    std::vector<double> band;
    for (const QJsonValue &v : QJsonDocument::fromJson(cellFile.readAll()).object().value(QStringLiteral("band_alpha_0.1")).toArray())
        band.push_back(v.isDouble() ? v.toDouble() : std::nan(""));
    // Two failed unseen-task trajectories, as the paper's example figure.
    std::map<QString, std::pair<std::vector<double>, std::vector<double>>> failed;
    QTextStream in(&scoreFile);
    in.readLine();
    while (!in.atEnd()) {
        const QStringList c = in.readLine().split(u',');
        if (c.size() < 7 || c[1] != QLatin1String("unseen") || c[3] != QLatin1String("0"))
            continue;
        if (failed.size() >= 2 && !failed.count(c[0]))
            continue;
        failed[c[0]].first.push_back(c[5].toDouble());
        failed[c[0]].second.push_back(c[6].toDouble());
    }
    for (const auto &[key, py] : failed) {
        ScoreCurve curve;
        curve.title = QStringLiteral("%1 %2 (unseen task)").arg(dataset, key);
        curve.scores = py.first;
        for (size_t t = 0; t < py.first.size(); ++t) {
            curve.band.push_back(band.empty() ? std::nan("") : band[std::min(t, band.size() - 1)]);
            if (curve.detectedOnset < 0 && !band.empty() && py.first[t] >= curve.band.back())
                curve.detectedOnset = int(t);
            if (curve.annotatedOnset < 0 && py.second[t] > 0.5)
                curve.annotatedOnset = int(t);
        }
        curves.push_back(curve);
    }
    return curves;
}

} // namespace

QStringList renderExperimentFigures(const QJsonObject &results, const QString &outputDir, QString *error)
{
    // Qt Charts draws with widgets: main() creates a QApplication for the commands that draw.
    if (!qobject_cast<QApplication *>(QCoreApplication::instance())) {
        *error = QStringLiteral("figures need a widgets application object");
        return {};
    }
    QDir dir(outputDir);
    dir.mkpath(QStringLiteral("figures"));
    QStringList written;
    QStringList problems;
    const QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
    for (auto d = datasets.begin(); d != datasets.end(); ++d) {
        const QJsonObject methods = d.value().toObject();
        std::vector<TradeoffSeries> series;
        double annotated = std::nan("");
        for (const QString &m : overallMethods()) {
            const QJsonArray alphas = methods.value(m).toObject().value(QStringLiteral("unseen_alphas")).toArray();
            if (alphas.isEmpty())
                continue;
            TradeoffSeries s;
            s.method = m;
            for (const QJsonValue &a : alphas) {
                const QJsonObject row = a.toObject();
                s.alphas.push_back(row.value(QStringLiteral("alpha")).toDouble());
                s.detectedOnset.push_back(mean(row.value(QStringLiteral("mean_detected_onset"))));
                s.balancedAccuracy.push_back(mean(row.value(QStringLiteral("balanced_accuracy"))));
                if (std::isnan(annotated))
                    annotated = mean(row.value(QStringLiteral("mean_annotated_onset")));
            }
            series.push_back(s);
        }
        QString e;
        if (!series.empty()) {
            const QString path = dir.filePath(QStringLiteral("figures/tradeoff-%1.png").arg(d.key()));
            if (renderTradeoffFigure(series, annotated, QStringLiteral("%1, unseen tasks").arg(d.key()), path, &e))
                written << path;
            else
                problems << e;
        }
        if (methods.contains(QStringLiteral("FailureSpot-MLP p=0.2 b=0"))) {
            Heatmap h;
            h.title = QStringLiteral("%1: unseen timestamp AUROC").arg(d.key());
            h.rowAxis = QStringLiteral("weak-supervision pretraining data");
            h.columnAxis = QStringLiteral("timestamp-annotation budget");
            h.rowLabels = {QStringLiteral("20 %"), QStringLiteral("40 %"), QStringLiteral("60 %"), QStringLiteral("80 %")};
            h.columnLabels = {QStringLiteral("0 %"), QStringLiteral("5 %"), QStringLiteral("10 %"), QStringLiteral("15 %"), QStringLiteral("20 %")};
            for (double p : {0.2, 0.4, 0.6, 0.8}) {
                std::vector<double> row;
                for (double b : {0.0, 0.05, 0.1, 0.15, 0.2})
                    row.push_back(mean(methods.value(QStringLiteral("FailureSpot-MLP p=%1 b=%2").arg(p).arg(b)).toObject()
                                           .value(QStringLiteral("metrics")).toObject().value(QStringLiteral("unseen.timestamp_auroc"))));
                h.values.push_back(row);
            }
            const QString path = dir.filePath(QStringLiteral("figures/scaling-%1.png").arg(d.key()));
            if (renderHeatmap(h, path, &e))
                written << path;
            else
                problems << e;
        }
        const std::vector<ScoreCurve> curves = exampleCurves(outputDir, d.key());
        if (!curves.empty()) {
            const QString path = dir.filePath(QStringLiteral("figures/examples-%1.png").arg(d.key()));
            if (renderScoreCurves(curves, path, &e))
                written << path;
            else
                problems << e;
        }
    }
    *error = problems.join(QStringLiteral("; "));
    return written;
}

} // namespace failurespot::cli
