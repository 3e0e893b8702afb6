#include "command.h"
#include "commandoptions.h"
#include "datasetoption.h"

#include "cliprogress.h"
#include "data/dataerror.h"
#include "data/rolloutdataset.h"
#include "signals/weaksupervision.h"

#include <QCommandLineParser>
#include <QFile>

namespace failurespot::cli {

namespace {

std::optional<float> floatOption(const QCommandLineParser &parser, const QCommandLineOption &option, bool &ok)
{
    if (!parser.isSet(option))
        return std::nullopt;
    const float value = parser.value(option).toFloat(&ok);
    return value;
}

} // namespace

int runSignals(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Computes the weak-supervision signals of every trajectory: chunk consistency c, full-chunk "
        "magnitude r, executed magnitude r_exec, the combined s and the pseudo-label. The "
        "percentiles are taken over every trajectory in FILE; etas not given are chosen by the "
        "rule in docs/method.md."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file or folder"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("CSV to write"), QStringLiteral("signals.csv"));
    const QCommandLineOption eta1(QStringLiteral("eta1"), QStringLiteral("weight of the full-chunk magnitude"), QStringLiteral("X"));
    const QCommandLineOption eta2(QStringLiteral("eta2"), QStringLiteral("weight of the executed magnitude"), QStringLiteral("Y"));
    const QCommandLineOption beta(QStringLiteral("beta"), QStringLiteral("EMA smoothing (default 0.8)"), QStringLiteral("B"));
    parser.addOptions({output, eta1, eta2, beta, featuresOption()});
    parser.process(arguments);
    if (!positionals(parser, 1) || !parser.isSet(output))
        return usage(parser);
    bool ok = true;
    WeakSupervisionOptions options;
    options.eta1 = floatOption(parser, eta1, ok);
    options.eta2 = floatOption(parser, eta2, ok);
    if (auto b = floatOption(parser, beta, ok))
        options.beta = *b;
    if (!ok || options.beta < 0.0f || options.beta >= 1.0f)
        return fail(QStringLiteral("signals"), QStringLiteral("--eta1 and --eta2 need numbers, --beta a number in [0, 1)"));
    try {
        auto dataset = openDataset(parser, parser.positionalArguments().first());
        CliProgress progress(QStringLiteral("signals"));
        auto report = progress.callback();
        std::vector<ActionSignals> signals;
        std::vector<int> failed;
        std::vector<QString> keys;
        for (const TrajectoryInfo &t : dataset->trajectories()) {
            if (!report(t.index, dataset->size(), QStringLiteral("reading")))
                throw Cancelled{};
            signals.push_back(signalsForTrajectory(dataset->info(), t, dataset->loadTrajectory(t.index)));
            failed.push_back(t.hasSuccess ? int(!t.success) : -1);
            keys.push_back(t.key);
        }
        report(dataset->size(), dataset->size(), QStringLiteral("reading"));
        progress.finish();
        const WeakSupervision model = fitWeakSupervision(signals, failed, options);
        QFile file(parser.value(output));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
            return fail(QStringLiteral("signals"), QStringLiteral("%1: cannot write: %2").arg(file.fileName(), file.errorString()));
        QTextStream csv(&file);
        csv.setRealNumberPrecision(8);
        csv << "trajectory,t,c,r,r_exec,s,pseudo\n";
        for (size_t i = 0; i < signals.size(); ++i) {
            const ActionSignals &s = signals[i];
            const Eigen::VectorXf combined = combineSignals(s, model.weights);
            const Eigen::VectorXf pseudo = pseudoLabels(s, model);
            for (Eigen::Index t = 0; t < combined.size(); ++t)
                csv << keys[i] << ',' << t << ',' << s.consistency[t] << ',' << s.magnitude[t] << ','
                    << s.execMagnitude[t] << ',' << combined[t] << ',' << pseudo[t] << '\n';
        }
        csv.flush();
        if (file.error() != QFile::NoError)
            return fail(QStringLiteral("signals"), QStringLiteral("%1: %2").arg(file.fileName(), file.errorString()));
        err() << QStringLiteral("signals: eta1 = %1, eta2 = %2, beta = %3 (%4); s_low = %5, s_high = %6\n")
                     .arg(model.weights.eta1).arg(model.weights.eta2).arg(model.weights.beta)
                     .arg(model.etaRule).arg(model.sLow).arg(model.sHigh);
        return Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("signals"), e.text());
    } catch (const Cancelled &) {
        return fail(QStringLiteral("signals"), QStringLiteral("cancelled"));
    }
}

} // namespace failurespot::cli
