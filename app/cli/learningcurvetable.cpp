#include "learningcurvetable.h"

#include "experimentrunreport.h"
#include "command.h"
#include "figures.h"
#include "experiment/learningcurverunner.h"

#include <QDir>
#include <QJsonArray>

#include <cmath>
#include <tuple>

namespace failurespot::cli {

namespace {

std::vector<double> numbers(const QJsonValue &v)
{
    std::vector<double> out;
    for (const QJsonValue &x : v.toArray())
        out.push_back(x.isDouble() ? x.toDouble() : std::nan(""));
    return out;
}

QString fileSafe(QString s)
{
    for (QChar &c : s)
        if (!c.isLetterOrNumber() && c != u'-' && c != u'.')
            c = u'_';
    return s;
}

} // namespace

QStringList renderLearningCurveFigures(const QJsonObject &results, const QString &outputDir, QString *error)
{
    QStringList written;
    QDir dir(outputDir);
    dir.mkpath(QStringLiteral("figures"));
    const QJsonObject datasets = results.value(QStringLiteral("datasets")).toObject();
    for (auto d = datasets.begin(); d != datasets.end(); ++d) {
        const QJsonObject starts = d.value().toObject().value(QStringLiteral("starts")).toObject();
        for (auto s = starts.begin(); s != starts.end(); ++s) {
            const QJsonObject mean = s.value().toObject().value(QStringLiteral("mean")).toObject();
            const QJsonObject ci = s.value().toObject().value(QStringLiteral("ci95")).toObject();
            const bool singleTask = d.value().toObject().value(QStringLiteral("single_task")).toBool();
            for (const auto &[group, metric] : {std::pair{QStringLiteral("seen"), QStringLiteral("seen.timestamp_auroc")},
                                                std::pair{QStringLiteral("unseen"), QStringLiteral("unseen.timestamp_auroc")}}) {
                if (singleTask && group == QLatin1String("unseen"))
                    continue; // no unseen tasks: nothing to draw
                for (const auto &[axis, xKey, xTitle] :
                     {std::tuple{QString(), QStringLiteral("labels"), QStringLiteral("Labeled trajectories (audit included)")},
                      std::tuple{QStringLiteral("-minutes"), QStringLiteral("minutes"), QStringLiteral("Annotator-minutes (cost model)")}}) {
                    std::vector<LearningCurveSeries> series;
                    for (auto st = mean.begin(); st != mean.end(); ++st)
                        series.push_back({st.key(), numbers(st.value().toObject().value(xKey)),
                                          numbers(st.value().toObject().value(metric)), numbers(ci.value(st.key()).toObject().value(metric))});
                    const QString path = dir.filePath(
                        QStringLiteral("figures/learning-curve-%1-%2-%3%4.png").arg(fileSafe(d.key()), s.key(), group, axis));
                    const QString title = QStringLiteral("%1, %2 tasks (start: %3)").arg(d.key(), group, s.key());
                    if (renderLearningCurves(series, title, QStringLiteral("Timestamp AUROC"), path, error, xTitle))
                        written << path;
                    else
                        return written;
                }
            }
        }
    }
    return written;
}

int runLearningCurveTable(const LearningCurvePlan &plan, bool figures, std::atomic<bool> &cancel)
{
    return runExperimentWork(cancel, QStringLiteral("curves"), [&](const ProgressCallback &progress, const std::function<void()> &finish) {
        const ExperimentRun run = runLearningCurves(plan, progress);
        finish();
        reportExperimentRun(run, plan.shard, plan.outputDir);
        if (run.results.isEmpty())
            return int(Ok);
        out() << "wrote " << plan.outputDir << "/learning-curves.json and learning-curves.md" << Qt::endl;
        const QJsonObject winners = run.results.value(QStringLiteral("winner")).toObject();
        for (auto w = winners.begin(); w != winners.end(); ++w)
            out() << "winner (start " << w.key() << "): " << w.value().toObject().value(QStringLiteral("strategy")).toString() << "\n";
        if (figures) {
            QString error;
            for (const QString &f : renderLearningCurveFigures(run.results, plan.outputDir, &error))
                out() << "figure " << f << "\n";
            if (!error.isEmpty())
                err() << "failurespot-cli experiment: figures: " << error << Qt::endl;
        }
        return int(Ok);
    });
}

} // namespace failurespot::cli
