#include "command.h"

#include <QApplication>
#include <QCoreApplication>

#include <algorithm>
#include <cstring>
#include <memory>

using namespace failurespot::cli;

namespace {

int usage()
{
    err() << "usage: failurespot-cli COMMAND [options]\n\ncommands:\n";
    qsizetype width = 0;
    for (const Command &c : commands())
        width = std::max(width, c.name.size());
    // Two spaces past the longest name, so no name runs into its summary.
    for (const Command &c : commands())
        err() << "  " << c.name.leftJustified(width + 2) << c.summary << "\n";
    err() << "\n'failurespot-cli COMMAND --help' describes a command's options." << Qt::endl;
    return Usage;
}

} // namespace

int main(int argc, char *argv[])
{
    // Figures are drawn with Qt Charts, which needs a widgets application; every other command
    // stays a plain core application. Without a display the figures render offscreen.
    const bool drawsFigures = argc > 1 && (std::strcmp(argv[1], "experiment") == 0 || std::strcmp(argv[1], "figures") == 0 ||
                                          std::strcmp(argv[1], "modes") == 0);
    if (drawsFigures && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> application =
        drawsFigures ? std::make_unique<QApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("failurespot-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(FS_VERSION));
    QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2 || arguments[1] == QLatin1String("--help") || arguments[1] == QLatin1String("-h"))
        return usage();
    if (arguments[1] == QLatin1String("--version")) {
        out() << "failurespot-cli " << FS_VERSION << Qt::endl;
        return Ok;
    }
    for (const Command &c : commands()) {
        if (c.name == arguments[1]) {
            // The command's parser sees "failurespot-cli COMMAND" as its program name.
            arguments[0] += u' ' + arguments[1];
            arguments.removeAt(1);
            return c.run(arguments);
        }
    }
    err() << "failurespot-cli: unknown command '" << arguments[1] << "'\n";
    return usage();
}
