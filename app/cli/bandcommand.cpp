#include "command.h"
#include "commandoptions.h"

#include "conformal/functionalband.h"
#include "data/dataerror.h"
#include "experiment/scoretable.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace failurespot::cli {

namespace {

QJsonArray toArray(const Eigen::VectorXd &v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(std::isinf(v[i]) ? QJsonValue(QStringLiteral("inf")) : QJsonValue(v[i]));
    return a;
}

} // namespace

int runBand(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Calibrates the one-sided functional conformal band on the score curves of the given "
        "successful trajectories and writes every intermediate value, so it can be checked from outside."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("SCORES.csv"), QStringLiteral("trajectory,t,score[,p] (or trajectory,t,p)"));
    const QCommandLineOption calibration(QStringLiteral("calibration"), QStringLiteral("successful calibration trajectories: K1,K2,... or @FILE"), QStringLiteral("IDS"));
    const QCommandLineOption alpha(QStringLiteral("alpha"), QStringLiteral("significance level in (0, 1)"), QStringLiteral("A"));
    const QCommandLineOption quantile(QStringLiteral("quantile"), QStringLiteral("linear (SAFE, the experiments) or rank (the conformal guarantee; default)"),
                                      QStringLiteral("MODE"), QStringLiteral("rank"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("seed of the Y1/Y2 split (default 0)"), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption explain(QStringLiteral("explain"), QStringLiteral("JSON to write"), QStringLiteral("out.json"));
    parser.addOptions({calibration, alpha, quantile, seed, explain});
    parser.process(arguments);
    BandQuantile q{};
    bool okAlpha = false, okSeed = false;
    const double a = parser.value(alpha).toDouble(&okAlpha);
    const unsigned s = parser.value(seed).toUInt(&okSeed);
    if (!positionals(parser, 1) || !parser.isSet(calibration) || !parser.isSet(explain) || !okAlpha || !okSeed ||
        !parseBandQuantile(parser.value(quantile), q))
        return usage(parser);
    try {
        const QString scoresPath = parser.positionalArguments().first();
        const auto scores = readScoreTable(scoresPath);
        const QStringList ids = readIdList(parser.value(calibration));
        std::vector<Eigen::VectorXf> curves;
        int longest = 0;
        for (const auto &[key, p] : scores)
            longest = std::max(longest, int(p.size()));
        for (const QString &id : ids) {
            const auto it = scores.find(id);
            if (it == scores.end())
                return fail(QStringLiteral("band"), DataError::format(scoresPath, id, QStringLiteral("p"), QStringLiteral("calibration trajectory has no scores")));
            curves.push_back(it->second);
        }
        const ConformalBand b = calibrateBand(curves, a, q, s, longest);
        QJsonArray y1, y2;
        for (int i : b.y1)
            y1.append(ids[i]);
        for (int i : b.y2)
            y2.append(ids[i]);
        const QJsonObject o{{QStringLiteral("alpha"), a},
                            {QStringLiteral("quantile"), bandQuantileName(q)},
                            {QStringLiteral("seed"), qint64(s)},
                            {QStringLiteral("length"), longest},
                            {QStringLiteral("Y1"), y1},
                            {QStringLiteral("Y2"), y2},
                            {QStringLiteral("R"), toArray(b.scores)},
                            {QStringLiteral("h"), std::isinf(b.h) ? QJsonValue(QStringLiteral("inf")) : QJsonValue(b.h)},
                            {QStringLiteral("mu"), toArray(b.mu)},
                            {QStringLiteral("sigma"), toArray(b.sigma)},
                            {QStringLiteral("band"), toArray(b.band)}};
        QFile file(parser.value(explain));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return fail(QStringLiteral("band"), QStringLiteral("%1: cannot write: %2").arg(file.fileName(), file.errorString()));
        file.write(QJsonDocument(o).toJson(QJsonDocument::Indented));
        out() << QStringLiteral("band at alpha %1 (%2 quantile): h = %3, |Y1| = %4, |Y2| = %5, written to %6")
                     .arg(a).arg(bandQuantileName(q)).arg(b.h).arg(b.y1.size()).arg(b.y2.size()).arg(file.fileName())
              << Qt::endl;
        return Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("band"), e.text());
    } catch (const std::invalid_argument &e) {
        return fail(QStringLiteral("band"), QString::fromUtf8(e.what()));
    }
}

} // namespace failurespot::cli
