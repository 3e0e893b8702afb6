#include "palette.h"
#include "textinputshortcutguard.h"
#include "workbenchsettings.h"
#include "workbenchwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>

using namespace failurespot;

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("FailureSpot Workbench"));
    QApplication::setOrganizationName(QStringLiteral("FailureSpot"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("FailureSpot Workbench: label when robot policies start to fail"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file or folder to open"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("open FILE, wait until the queue, video and curves are shown, "
                                                       "save the window as PNG and exit"),
                                        QStringLiteral("OUT.png"));
    const QCommandLineOption timeout(QStringLiteral("screenshot-timeout"),
                                     QStringLiteral("give up waiting after SECONDS (default 600)"), QStringLiteral("SECONDS"),
                                     QStringLiteral("600"));
    parser.addOption(screenshot);
    parser.addOption(timeout);
    parser.process(app);

    applyTheme(WorkbenchSettings::theme().get());
    TextInputShortcutGuard::install(app);
    WorkbenchWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    const bool opened = files.isEmpty() || window.openDataset(files.first());
    if (parser.isSet(screenshot)) {
        if (!opened || files.isEmpty()) {
            std::fprintf(stderr, "failurespot: --screenshot needs a FILE that opens\n");
            return 1;
        }
        const QString out = parser.value(screenshot);
        auto save = [&window, out] {
            // One more turn of the event loop so the last repaint lands before the grab.
            QTimer::singleShot(200, &window, [&window, out] {
                const bool saved = window.grab().save(out);
                if (!saved)
                    std::fprintf(stderr, "failurespot: cannot write %s\n", qPrintable(out));
                QApplication::exit(saved ? 0 : 1);
            });
        };
        if (window.isReady())
            save();
        QObject::connect(&window, &WorkbenchWindow::ready, &window, save);
        QTimer::singleShot(parser.value(timeout).toInt() * 1000, &window, [] {
            std::fprintf(stderr, "failurespot: the window was not ready in time\n");
            QApplication::exit(2);
        });
    }
    return app.exec();
}
