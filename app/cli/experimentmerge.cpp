#include "command.h"
#include "commandoptions.h"

#include "data/dataerror.h"
#include "experimentfigures.h"
#include "experiment/experimentmerge.h"
#include "learningcurvetable.h"

#include <QCommandLineParser>

namespace failurespot::cli {

int runExperimentMerge(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Builds an experiment's results from the cells of one or more experiment folders: the outputs of "
        "`experiment --shard I/N`, or one folder the shards shared. The folders must hold the same "
        "configuration (DIR/experiment.json: data fingerprints, seeds, methods, options). Copies the cells "
        "into OUT, then writes results.json and tables.md (or learning-curves.json and .md) and the "
        "figures; when cells are missing, names them and writes no results."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("experiment folders to merge"), QStringLiteral("DIR [DIR...]"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("output folder (may be one of the DIRs)"),
                                    QStringLiteral("OUT"));
    const QCommandLineOption noFigures(QStringLiteral("no-figures"), QStringLiteral("skip the PNG figures"));
    parser.addOptions({output, noFigures});
    parser.process(arguments);
    if (parser.positionalArguments().isEmpty() || !parser.isSet(output))
        return usage(parser);
    const QString outDir = parser.value(output);
    MergeReport report;
    try {
        report = mergeExperiments(parser.positionalArguments(), outDir);
    } catch (const DataError &e) {
        return fail(QStringLiteral("experiment merge"), e.text());
    }
    for (const QString &c : report.corrupt)
        err() << "failurespot-cli experiment merge: skipped corrupt cell " << c << "\n";
    if (!report.missing.isEmpty()) {
        err() << "failurespot-cli experiment merge: " << report.missing.size() << " of " << report.cells
              << " cells are missing (rerun the shards that own them, or `experiment` without --shard on " << outDir << "):\n";
        for (const QString &id : report.missing)
            err() << "  " << id << "\n";
        return Failed;
    }
    const bool curves = report.kind == QLatin1String("learning-curve");
    out() << "merged " << report.cells << " cells (" << report.copied << " copied); wrote " << outDir
          << (curves ? "/learning-curves.json and learning-curves.md" : "/results.json and tables.md") << Qt::endl;
    if (!parser.isSet(noFigures)) {
        QString error;
        const QStringList written = curves ? renderLearningCurveFigures(report.results, outDir, &error)
                                           : renderExperimentFigures(report.results, outDir, &error);
        for (const QString &f : written)
            out() << "figure " << f << "\n";
        if (!error.isEmpty())
            err() << "failurespot-cli experiment merge: figures: " << error << Qt::endl;
    }
    return Ok;
}

} // namespace failurespot::cli
