#include "commandoptions.h"

#include "command.h"

#include "experiment/experimentmethods.h"
#include "store/storebackend.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include <algorithm>

namespace failurespot::cli {

int usage(const QCommandLineParser &parser)
{
    err() << parser.helpText();
    return Usage;
}

bool positionals(const QCommandLineParser &parser, qsizetype count)
{
    return parser.positionalArguments().size() == count;
}

bool databaseExists(const QString &location)
{
    return StoreBackend::isServerLocation(location) || QFileInfo::exists(location);
}

void scaleEpochs(ExperimentOptions &options, double factor)
{
    auto scaled = [factor](int epochs) { return std::max(1, int(epochs * factor + 0.5)); };
    options.mlpEpochs = scaled(options.mlpEpochs);
    options.safeMlpEpochs = scaled(options.safeMlpEpochs);
    options.lstmEpochs = scaled(options.lstmEpochs);
    options.fineTuneEpochs = scaled(options.fineTuneEpochs);
}

std::atomic<bool> &cancelFlag()
{
    static std::atomic<bool> cancel{false};
    return cancel;
}

} // namespace failurespot::cli
