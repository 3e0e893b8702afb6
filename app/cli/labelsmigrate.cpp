#include "labelsmigrate.h"

#include "cliprogress.h"
#include "command.h"
#include "commandoptions.h"
#include "store/labelstore.h"
#include "store/storebackend.h"
#include "store/storemigration.h"

#include <QCommandLineParser>
#include <QFileInfo>

namespace failurespot::cli {

int runLabelsMigrate(const QStringList &arguments)
{
    const QString command = QStringLiteral("labels");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Copies a whole project (datasets, trajectories, annotations, the event log with its undo/redo "
        "state, model versions, rounds) from one label database to another: a SQLite file or "
        "postgresql://user@host:port/dbname (password from PGPASSWORD or ~/.pgpass, never the URL), "
        "either direction. The target is written in one transaction; a target that holds any data is "
        "refused unless --force, which replaces it. See docs/label-store.md."));
    parser.addHelpOption();
    const QCommandLineOption from(QStringLiteral("from"), QStringLiteral("database to copy"), QStringLiteral("DB1"));
    const QCommandLineOption to(QStringLiteral("to"), QStringLiteral("database to write (a SQLite file is created if missing)"),
                                QStringLiteral("DB2"));
    const QCommandLineOption force(QStringLiteral("force"), QStringLiteral("replace the contents of a non-empty target"));
    parser.addOptions({from, to, force});
    parser.process(arguments);
    if (!parser.isSet(from) || !parser.isSet(to) || !parser.positionalArguments().isEmpty())
        return usage(parser);
    const QString source = parser.value(from), target = parser.value(to);
    // Opening a missing file would create an empty database and copy nothing.
    if (!databaseExists(source))
        return fail(command, QStringLiteral("%1: no such label database").arg(source));
    LabelStore in(source);
    LabelStore out(target);
    CliProgress progress(QStringLiteral("labels migrate"));
    try {
        const qint64 rows = copyLabelStore(in, out, parser.isSet(force), progress.callback());
        progress.finish();
        err() << QStringLiteral("labels: copied %1 rows from %2 to %3\n").arg(rows).arg(source, target);
    } catch (const Cancelled &) {
        progress.finish();
        return fail(command, QStringLiteral("cancelled; %1 is unchanged").arg(target));
    }
    return Ok;
}

} // namespace failurespot::cli
