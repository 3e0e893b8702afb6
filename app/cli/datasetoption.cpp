#include "datasetoption.h"

#include <QCommandLineParser>

namespace failurespot::cli {

namespace {
const QString kFeatures = QStringLiteral("features");
}

QCommandLineOption featuresOption()
{
    return QCommandLineOption(kFeatures,
                              QStringLiteral("LeRobot datasets: the per-frame column to use as the detector's features "
                                             "(default: the numeric features of meta/info.json)"),
                              QStringLiteral("COLUMN"));
}

std::unique_ptr<RolloutDataset> openDataset(const QCommandLineParser &parser, const QString &path)
{
    const bool known = parser.optionNames().contains(kFeatures);
    return openRolloutDataset(path, known ? parser.value(kFeatures) : QString());
}

} // namespace failurespot::cli
