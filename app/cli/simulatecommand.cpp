#include "command.h"
#include "commandoptions.h"

#include "cliprogress.h"
#include "data/dataerror.h"
#include "sim/rolloutsimulator.h"

#include <QCommandLineParser>
#include <QElapsedTimer>

#include <stdexcept>

namespace failurespot::cli {

namespace {

bool readInt(const QCommandLineParser &parser, const QCommandLineOption &option, int &value)
{
    if (!parser.isSet(option))
        return true;
    bool ok = false;
    value = parser.value(option).toInt(&ok);
    return ok;
}

} // namespace

int runSimulate(const QStringList &arguments)
{
    const QString name = QStringLiteral("simulate");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulates LIBERO-10-like rollouts of a chunking VLA policy with injected failures and "
        "ground-truth deviation labels, and writes them as a FailureSpot rollout file."));
    parser.addHelpOption();
    const QCommandLineOption policy(QStringLiteral("policy"), QStringLiteral("pi0, pi0-fast or openvla"), QStringLiteral("NAME"));
    const QCommandLineOption tasks(QStringLiteral("tasks"), QStringLiteral("number of tasks, 1 to 10 (default 10)"), QStringLiteral("N"));
    const QCommandLineOption rollouts(QStringLiteral("rollouts"), QStringLiteral("rollouts per task (default 50)"), QStringLiteral("N"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("random seed (default 0)"), QStringLiteral("N"));
    const QCommandLineOption featureDim(QStringLiteral("feature-dim"), QStringLiteral("hidden-state width F (default 256)"), QStringLiteral("F"));
    const QCommandLineOption featureModel(QStringLiteral("feature-model"),
                                          QStringLiteral("v2 (default, calibrated against real hidden states) or v1 "
                                                         "(the model of earlier results)"),
                                          QStringLiteral("MODEL"));
    const QCommandLineOption frameSize(QStringLiteral("frame-size"), QStringLiteral("frame width and height, 16 to 256 (default 128)"), QStringLiteral("PX"));
    const QCommandLineOption threads(QStringLiteral("threads"), QStringLiteral("worker threads (default: one per core)"), QStringLiteral("N"));
    const QCommandLineOption noFrames(QStringLiteral("no-frames"), QStringLiteral("leave frames out"));
    const QCommandLineOption cameras(QStringLiteral("cameras"),
                                     QStringLiteral("cameras to render, comma-separated: agentview, wrist "
                                                    "(default agentview)"),
                                     QStringLiteral("LIST"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("the file to write"), QStringLiteral("FILE.h5"));
    parser.addOptions({policy, tasks, rollouts, seed, featureDim, featureModel, frameSize, threads, noFrames, cameras, output});
    parser.process(arguments);
    if (!parser.positionalArguments().isEmpty() || !parser.isSet(output) || !parser.isSet(policy))
        return usage(parser);
    SimulationOptions options;
    options.policy = parser.value(policy);
    options.threads = 0;
    int seedValue = 0;
    if (!readInt(parser, tasks, options.tasks) || !readInt(parser, rollouts, options.rolloutsPerTask)
        || !readInt(parser, featureDim, options.featureDim) || !readInt(parser, frameSize, options.frameSize)
        || !readInt(parser, threads, options.threads) || !readInt(parser, seed, seedValue) || seedValue < 0)
        return fail(name, QStringLiteral("--tasks, --rollouts, --seed, --feature-dim, --frame-size and --threads need whole numbers"));
    options.seed = std::uint64_t(seedValue);
    if (parser.isSet(noFrames))
        options.frameSize = 0;
    if (parser.isSet(featureModel)) {
        const auto model = featureModelByName(parser.value(featureModel));
        if (!model)
            return fail(name, QStringLiteral("unknown --feature-model '%1' (expected v1 or v2)").arg(parser.value(featureModel)));
        options.featureModel = *model;
    }
    if (parser.isSet(cameras)) {
        options.cameras.clear();
        for (const QString &cameraName : parser.value(cameras).split(u',', Qt::SkipEmptyParts)) {
            const auto camera = FrameRenderer::cameraByName(cameraName.trimmed());
            if (!camera)
                return fail(name, QStringLiteral("unknown camera '%1' in --cameras (expected agentview or wrist)")
                                      .arg(cameraName.trimmed()));
            options.cameras.push_back(*camera);
        }
    }
    try {
        const RolloutSimulator simulator(options);
        QElapsedTimer clock;
        clock.start();
        CliProgress progress(name);
        const SimulationSummary summary = simulator.write(parser.value(output), progress.callback());
        progress.finish();
        out() << "wrote " << summary.written << " " << options.policy << " rollouts to " << parser.value(output)
              << ": success rate " << QString::number(100.0 * summary.successes / std::max(1, summary.written), 'f', 1)
              << " % in " << QString::number(clock.elapsed() / 1000.0, 'f', 1) << " s" << Qt::endl;
        return Ok;
    } catch (const std::invalid_argument &e) {
        return fail(name, QString::fromUtf8(e.what()));
    } catch (const DataError &e) {
        return fail(name, e.text());
    } catch (const Cancelled &) {
        return fail(name, QStringLiteral("cancelled; nothing was written"));
    }
}

} // namespace failurespot::cli
