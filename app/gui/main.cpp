#include "datasetwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("FailureSpot Workbench"));
    QApplication::setOrganizationName(QStringLiteral("FailureSpot"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("FailureSpot Workbench"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file or folder to open"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("open FILE, save the window as PNG and exit"),
                                        QStringLiteral("OUT.png"));
    parser.addOption(screenshot);
    parser.process(app);

    failurespot::DatasetWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    const bool opened = files.isEmpty() || window.openDataset(files.first());
    if (parser.isSet(screenshot)) {
        // Let the window lay itself out and paint once before grabbing it.
        QTimer::singleShot(300, &window, [&] {
            const bool saved = window.grab().save(parser.value(screenshot));
            QApplication::exit(saved && opened ? 0 : 1);
        });
    }
    return app.exec();
}
