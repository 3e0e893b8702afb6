#include "labelsmodes.h"

#include "command.h"
#include "commandoptions.h"

#include "store/labelstore.h"
#include "store/storebackend.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace failurespot::cli {

namespace {

const QString kLabelsModesCommand = QStringLiteral("labels modes");

void print(const FailureTaxonomy &taxonomy)
{
    out() << QStringLiteral("%1  %2  %3  %4\n").arg(QStringLiteral("order"), 5).arg(QStringLiteral("id"), -24)
                 .arg(QStringLiteral("name"), -32).arg(QStringLiteral("state"));
    for (const ModeDefinition &m : taxonomy.modes()) {
        out() << QStringLiteral("%1  %2  %3  %4\n").arg(m.order, 5).arg(m.id, -24).arg(m.name, -32)
                     .arg(m.retired ? QStringLiteral("retired") : QStringLiteral("active"));
        if (!m.description.isEmpty())
            out() << QStringLiteral("       %1\n").arg(m.description);
    }
}

QJsonArray toJson(const FailureTaxonomy &taxonomy)
{
    QJsonArray modes;
    for (const ModeDefinition &m : taxonomy.modes())
        modes.append(QJsonObject{{QStringLiteral("id"), m.id}, {QStringLiteral("name"), m.name},
                                 {QStringLiteral("description"), m.description}, {QStringLiteral("order"), m.order},
                                 {QStringLiteral("retired"), m.retired}});
    return modes;
}

} // namespace

int runLabelsModes(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Lists the failure modes of DB (a new database starts with the built-in ones), or edits them: "
        "--add ID NAME adds a mode, --rename ID NAME changes its name, --retire ID keeps it valid for "
        "the labels that carry it but no longer offers it, --restore ID offers it again. Every edit "
        "goes into the taxonomy's event log. See docs/labels.md \"Failure modes\"."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("DB"), QStringLiteral("label database (file or postgresql:// URL)"));
    parser.addPositionalArgument(QStringLiteral("NAME"), QStringLiteral("the name, with --add and --rename"), QStringLiteral("[NAME]"));
    const QCommandLineOption add(QStringLiteral("add"), QStringLiteral("add mode ID named NAME"), QStringLiteral("ID"));
    const QCommandLineOption rename(QStringLiteral("rename"), QStringLiteral("rename mode ID to NAME"), QStringLiteral("ID"));
    const QCommandLineOption retire(QStringLiteral("retire"), QStringLiteral("retire mode ID"), QStringLiteral("ID"));
    const QCommandLineOption restore(QStringLiteral("restore"), QStringLiteral("offer retired mode ID again"), QStringLiteral("ID"));
    const QCommandLineOption description(QStringLiteral("description"), QStringLiteral("with --add: what the mode means"),
                                         QStringLiteral("TEXT"));
    const QCommandLineOption author(QStringLiteral("author"), QStringLiteral("who makes the change (default: $USER)"),
                                    QStringLiteral("NAME"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print the modes as JSON"));
    parser.addOptions({add, rename, retire, restore, description, author, json});
    parser.process(arguments);
    const QStringList positional = parser.positionalArguments();
    const int edits = int(parser.isSet(add)) + int(parser.isSet(rename)) + int(parser.isSet(retire)) + int(parser.isSet(restore));
    const bool named = parser.isSet(add) || parser.isSet(rename);
    if (positional.size() != (named ? 2 : 1) || edits > 1 || (parser.isSet(description) && !parser.isSet(add)))
        return usage(parser);
    const QString db = positional.first();
    // Listing a typo must not create an empty database; an edit may start a new one.
    if (edits == 0 && !databaseExists(db))
        return fail(kLabelsModesCommand, QStringLiteral("%1: no such label database").arg(db));
    LabelStore store(db);
    const QString who = parser.isSet(author) ? parser.value(author) : qEnvironmentVariable("USER", QStringLiteral("cli"));
    if (parser.isSet(add)) {
        const ModeDefinition m = store.addMode({parser.value(add), positional.at(1), parser.value(description), 0, false}, who);
        err() << QStringLiteral("labels: added failure mode '%1' (\"%2\")\n").arg(m.id, m.name);
    } else if (parser.isSet(rename)) {
        const ModeDefinition m = store.renameMode(parser.value(rename), positional.at(1), who);
        err() << QStringLiteral("labels: failure mode '%1' is now named \"%2\"\n").arg(m.id, m.name);
    } else if (parser.isSet(retire) || parser.isSet(restore)) {
        const bool retiring = parser.isSet(retire);
        const ModeDefinition m = store.setModeRetired(parser.value(retiring ? retire : restore), retiring, who);
        err() << QStringLiteral("labels: failure mode '%1' is %2\n").arg(m.id, retiring ? QStringLiteral("retired") : QStringLiteral("active"));
    }
    const FailureTaxonomy taxonomy = store.taxonomy();
    if (parser.isSet(json))
        out() << QString::fromUtf8(QJsonDocument(toJson(taxonomy)).toJson(QJsonDocument::Indented));
    else
        print(taxonomy);
    return Ok;
}

} // namespace failurespot::cli
