#include "command.h"
#include "commandoptions.h"

#include "data/contactsheet.h"
#include "data/dataerror.h"

#include <QCommandLineParser>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace failurespot::cli {

int runContactSheet(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes a PNG with frames of chosen trajectories, one row each, frames at and after the "
        "ground-truth onset outlined in red (green after a recovery)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file"));
    const QCommandLineOption keys(QStringLiteral("trajectories"), QStringLiteral("comma-separated trajectory keys"), QStringLiteral("K1,K2"));
    const QCommandLineOption perMode(QStringLiteral("per-mode"), QStringLiteral("one clean success and one failure per gt_mode"));
    const QCommandLineOption columns(QStringLiteral("columns"), QStringLiteral("frames per row (default 8)"), QStringLiteral("N"), QStringLiteral("8"));
    const QCommandLineOption scale(QStringLiteral("scale"), QStringLiteral("frame enlargement (default 2)"), QStringLiteral("N"), QStringLiteral("2"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("PNG to write"), QStringLiteral("sheet.png"));
    parser.addOptions({keys, perMode, columns, scale, output});
    parser.process(arguments);
    ContactSheetOptions options;
    bool ok1 = false, ok2 = false;
    options.columns = parser.value(columns).toInt(&ok1);
    options.scale = parser.value(scale).toInt(&ok2);
    if (!positionals(parser, 1) || !parser.isSet(output) || !ok1 || !ok2 || options.columns < 1 ||
        options.scale < 1 || parser.isSet(keys) == parser.isSet(perMode))
        return usage(parser);
    try {
        auto dataset = openRolloutDataset(parser.positionalArguments().first());
        std::vector<int> picks;
        if (parser.isSet(perMode)) {
            picks = onePerFailureMode(*dataset);
        } else {
            for (const QString &key : parser.value(keys).split(u',', Qt::SkipEmptyParts)) {
                const int i = dataset->indexOf(key.trimmed());
                if (i < 0)
                    return fail(QStringLiteral("contact-sheet"), QStringLiteral("%1: no trajectory '%2'").arg(dataset->info().path, key));
                picks.push_back(i);
            }
        }
        cv::Mat bgr;
        cv::cvtColor(makeContactSheet(*dataset, picks, options), bgr, cv::COLOR_RGB2BGR);
        if (!cv::imwrite(parser.value(output).toStdString(), bgr))
            return fail(QStringLiteral("contact-sheet"), QStringLiteral("%1: cannot write the PNG").arg(parser.value(output)));
        out() << "wrote " << parser.value(output) << " (" << picks.size() << " trajectories)" << Qt::endl;
        return Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("contact-sheet"), e.text());
    }
}

} // namespace failurespot::cli
