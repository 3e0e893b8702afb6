#include "labelsoverlap.h"

#include "command.h"
#include "commandoptions.h"

#include "store/labelstore.h"
#include "store/storebackend.h"

#include <QCommandLineParser>
#include <QFileInfo>

namespace failurespot::cli {

int runLabelsOverlap(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Shows, or with FRACTION sets, the share of a dataset's trajectories that team mode hands to two "
        "annotators on purpose, for the agreement report (default 0.1; chosen by a hash of the key, so "
        "every client agrees). Without --dataset: every dataset in DB."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("DB"), QStringLiteral("label database (file or postgresql:// URL)"));
    parser.addPositionalArgument(QStringLiteral("FRACTION"), QStringLiteral("a number in [0, 1]"), QStringLiteral("[FRACTION]"));
    const QCommandLineOption dataset(QStringLiteral("dataset"), QStringLiteral("only this dataset"), QStringLiteral("FINGERPRINT"));
    parser.addOption(dataset);
    parser.process(arguments);
    const QStringList positional = parser.positionalArguments();
    if (positional.isEmpty() || positional.size() > 2)
        return usage(parser);
    const QString db = positional.first();
    if (!databaseExists(db))
        return fail(QStringLiteral("labels overlap"), QStringLiteral("%1: no such label database").arg(db));
    bool ok = true;
    const double fraction = positional.size() == 2 ? positional.at(1).toDouble(&ok) : -1.0;
    if (!ok)
        return fail(QStringLiteral("labels overlap"), QStringLiteral("FRACTION '%1' is not a number").arg(positional.at(1)));
    LabelStore store(db);
    const QStringList datasets = parser.isSet(dataset) ? QStringList{parser.value(dataset)} : store.datasets();
    for (const QString &fingerprint : datasets) {
        if (positional.size() == 2)
            store.setAgreementFraction(fingerprint, fraction); // StoreError(Validation) outside [0, 1]
        out() << fingerprint << ' ' << store.agreementFraction(fingerprint) << '\n';
    }
    return Ok;
}

} // namespace failurespot::cli
