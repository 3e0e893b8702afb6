#include "command.h"
#include "commandoptions.h"
#include "datasetoption.h"

#include "cliprogress.h"
#include "data/dataerror.h"
#include "data/datasetconversion.h"

#include <QCommandLineParser>

namespace failurespot::cli {

int runConvert(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes any readable rollout data (robomimic/LIBERO/robosuite HDF5, the pi0 LIBERO-10 "
        "JSON-lines folder, a FailureSpot file) as a FailureSpot rollout file."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("INPUT"), QStringLiteral("rollout file or folder"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")},
                                    QStringLiteral("the FailureSpot file to write"), QStringLiteral("FILE.h5"));
    const QCommandLineOption limit(QStringLiteral("limit"), QStringLiteral("convert only the first N trajectories"),
                                   QStringLiteral("N"));
    const QCommandLineOption noFrames(QStringLiteral("no-frames"), QStringLiteral("leave frames out"));
    parser.addOptions({output, limit, noFrames, featuresOption()});
    parser.process(arguments);
    if (!positionals(parser, 1) || !parser.isSet(output))
        return usage(parser);
    ConversionOptions options;
    options.frames = !parser.isSet(noFrames);
    if (parser.isSet(limit)) {
        bool ok = false;
        options.limit = parser.value(limit).toInt(&ok);
        if (!ok || options.limit < 0)
            return fail(QStringLiteral("convert"), QStringLiteral("--limit needs a whole number >= 0"));
    }
    try {
        auto dataset = openDataset(parser, parser.positionalArguments().first());
        CliProgress progress(QStringLiteral("convert"));
        const ConversionReport report =
            convertDataset(*dataset, parser.value(output), options, progress.callback());
        progress.finish();
        for (const QString &s : report.skipped)
            err() << "skipped: " << s << "\n";
        out() << "wrote " << report.written << " trajectories to " << parser.value(output) << Qt::endl;
        return report.skipped.isEmpty() ? Ok : Failed;
    } catch (const DataError &e) {
        return fail(QStringLiteral("convert"), e.text());
    } catch (const Cancelled &) {
        return fail(QStringLiteral("convert"), QStringLiteral("cancelled; nothing was written"));
    }
}

} // namespace failurespot::cli
