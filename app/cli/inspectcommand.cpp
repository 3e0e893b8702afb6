#include "command.h"
#include "commandoptions.h"
#include "datasetoption.h"

#include "data/dataerror.h"
#include "data/datasetsummary.h"

#include <QCommandLineParser>
#include <QJsonDocument>

namespace failurespot::cli {

int runInspect(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Describes a rollout file (FailureSpot, robomimic/LIBERO/robosuite HDF5, or the pi0 "
        "LIBERO-10 JSON-lines folder) from its metadata: policy, H, K, D, F, trajectory count, "
        "tasks, success rate, lengths, and what each trajectory carries."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file or folder"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print JSON, every trajectory"));
    const QCommandLineOption all(QStringLiteral("all"), QStringLiteral("list every trajectory in the text output"));
    parser.addOptions({json, all, featuresOption()});
    parser.process(arguments);
    if (!positionals(parser, 1))
        return usage(parser);
    const QString path = parser.positionalArguments().first();
    try {
        auto dataset = openDataset(parser, path);
        const DatasetSummary summary = summarize(*dataset);
        if (parser.isSet(json))
            out() << QJsonDocument(summaryToJson(summary, *dataset)).toJson(QJsonDocument::Indented);
        else
            out() << summaryToText(summary, *dataset, parser.isSet(all) ? dataset->size() : 20);
        out().flush();
        return summary.withProblems ? Failed : Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("inspect"), e.text());
    }
}

} // namespace failurespot::cli
