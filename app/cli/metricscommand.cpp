#include "command.h"
#include "commandoptions.h"

#include "conformal/functionalband.h"
#include "data/dataerror.h"
#include "experiment/scoretable.h"

#include <QCommandLineParser>
#include <QJsonDocument>

#include <cmath>

namespace failurespot::cli {

int runMetrics(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Timestamp and trajectory AUROC of the scores against the labels, and, with --calibration, "
        "the alarm metrics of the conformal band at each of the 15 alphas. Every trajectory in "
        "LABELS is evaluated; task_min_step is the shortest length per task over LABELS."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("SCORES.csv"), QStringLiteral("trajectory,t,score[,p] (or trajectory,t,p)"));
    parser.addPositionalArgument(QStringLiteral("LABELS.csv"), QStringLiteral("trajectory,task,success,t_dev,t_rec"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print JSON"));
    const QCommandLineOption calibration(QStringLiteral("calibration"), QStringLiteral("successful calibration trajectories (not evaluated): K1,K2 or @FILE"), QStringLiteral("IDS"));
    const QCommandLineOption quantile(QStringLiteral("quantile"), QStringLiteral("linear (default here, as the experiments) or rank"), QStringLiteral("MODE"), QStringLiteral("linear"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("band split seed (default 0)"), QStringLiteral("N"), QStringLiteral("0"));
    parser.addOptions({json, calibration, quantile, seed});
    parser.process(arguments);
    BandQuantile q{};
    if (!positionals(parser, 2) || !parseBandQuantile(parser.value(quantile), q))
        return usage(parser);
    try {
        const QString scoresPath = parser.positionalArguments()[0];
        const auto scores = readScoreTable(scoresPath);
        const auto labels = readLabelTable(parser.positionalArguments()[1]);
        const auto evaluated = joinScoresAndLabels(scores, labels, scoresPath);
        std::vector<std::pair<int, int>> lengths;
        for (const auto &t : evaluated)
            lengths.emplace_back(t.task, int(t.scores.size()));
        std::vector<ConformalBand> bands;
        if (parser.isSet(calibration)) {
            std::vector<Eigen::VectorXf> curves;
            int longest = 0;
            for (const auto &t : evaluated)
                longest = std::max(longest, int(t.scores.size()));
            for (const QString &id : readIdList(parser.value(calibration))) {
                const auto it = scores.find(id);
                if (it == scores.end())
                    return fail(QStringLiteral("metrics"), DataError::format(scoresPath, id, QStringLiteral("p"), QStringLiteral("calibration trajectory has no scores")));
                curves.push_back(it->second);
            }
            for (double a : standardAlphas())
                bands.push_back(calibrateBand(curves, a, q, parser.value(seed).toUInt(), longest));
        }
        const DetectionMetrics m = evaluateDetection(evaluated, taskMinimumSteps(lengths), bands);
        if (parser.isSet(json)) {
            QJsonObject o = metricsToJson(m);
            o.insert(QStringLiteral("quantile"), bands.empty() ? QJsonValue() : QJsonValue(bandQuantileName(q)));
            o.insert(QStringLiteral("trajectories"), int(evaluated.size()));
            out() << QJsonDocument(o).toJson(QJsonDocument::Indented);
            return Ok;
        }
        auto pct = [](double v) { return std::isnan(v) ? QStringLiteral("n/a") : QString::number(100.0 * v, 'f', 1); };
        out() << QStringLiteral("trajectories %1\n").arg(evaluated.size());
        out() << QStringLiteral("timestamp AUROC %1 (before task_min_step %2)\n").arg(pct(m.timestampAuroc), pct(m.timestampAurocEarly));
        out() << QStringLiteral("trajectory AUROC %1 (max over t < task_min_step; full length %2)\n").arg(pct(m.trajectoryAuroc), pct(m.trajectoryAurocFull));
        if (!m.perAlpha.empty()) {
            out() << QStringLiteral("band quantile: %1\n").arg(bandQuantileName(q));
            out() << "alpha  TPR_ts  TNR_ts  BalAcc  TPR_traj  TNR_traj  onset_detected  onset_annotated\n";
            for (const AlphaMetrics &a : m.perAlpha)
                out() << QStringLiteral("%1  %2  %3  %4  %5  %6  %7  %8\n")
                             .arg(a.alpha, 5, 'f', 2).arg(pct(a.tprTimestep), 6).arg(pct(a.tnrTimestep), 6).arg(pct(a.balancedAccuracy), 6)
                             .arg(pct(a.tprTrajectory), 8).arg(pct(a.tnrTrajectory), 8).arg(a.meanDetectedOnset, 14, 'f', 3)
                             .arg(a.meanAnnotatedOnset, 15, 'f', 3);
        }
        return Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("metrics"), e.text());
    } catch (const std::invalid_argument &e) {
        return fail(QStringLiteral("metrics"), QString::fromUtf8(e.what()));
    }
}

} // namespace failurespot::cli
