#include "actionregistry.h"
#include "palette.h"
#include "textinputshortcutguard.h"
#include "workbenchactions.h"
#include "retrainingcontroller.h"
#include "workbenchcontroller.h"
#include "workbenchsettings.h"
#include "workbenchwindow.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>
#include <functional>

using namespace failurespot;

namespace {

// --screenshot: wait until the window is ready (queue ranked, video and curves shown), apply
// the requested view, optionally retrain once, then save the real window and exit.
void scheduleScreenshot(WorkbenchWindow &window, const QString &out, const QString &trajectory, int timestamp, bool retrain,
                        bool modelTab)
{
    auto grab = [&window, out] {
        // A moment for the last frame to decode and every panel to repaint before the grab.
        QTimer::singleShot(600, &window, [&window, out] {
            // What the picture shows, for scripts and tests: a ranked queue, or why not.
            std::printf("failurespot: %s\n", qPrintable(window.readinessSummary()));
            std::fflush(stdout);
            const bool saved = window.grab().save(out);
            if (!saved)
                std::fprintf(stderr, "failurespot: cannot write %s\n", qPrintable(out));
            QApplication::exit(saved ? 0 : 1);
        });
    };
    auto arrange = [&window, trajectory, timestamp, modelTab, grab] {
        if (!trajectory.isEmpty() && !window.showTrajectory(trajectory))
            std::fprintf(stderr, "failurespot: no trajectory %s\n", qPrintable(trajectory));
        if (timestamp >= 0)
            window.controller()->seekTimestamp(timestamp);
        if (modelTab)
            window.showModelTab();
        grab();
    };
    // Training still going (the fine-tuning after a weak-only version, say) finishes first, so
    // the picture shows a settled window.
    auto afterTraining = [&window](std::function<void()> then) {
        if (!window.controller()->retraining()->isRunning())
            return then();
        auto *once = new QObject(&window);
        QObject::connect(window.controller(), &WorkbenchController::trainingEnded, once, [once, then] {
            once->deleteLater();
            then();
        });
    };
    auto onReady = [&window, retrain, arrange, afterTraining] {
        afterTraining([&window, retrain, arrange, afterTraining] {
            if (!retrain)
                return arrange();
            window.controller()->retrainNow();
            afterTraining(arrange);
        });
    };
    // Queued: ready() can come from inside the model's adoption, which then still moves the
    // queue's selection to its top; the view is arranged after that.
    if (window.isReady())
        QTimer::singleShot(0, &window, onReady);
    else
        QObject::connect(&window, &WorkbenchWindow::ready, &window, onReady,
                         Qt::ConnectionType(Qt::SingleShotConnection | Qt::QueuedConnection));
}

} // namespace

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
    const QCommandLineOption trajectory(QStringLiteral("trajectory"), QStringLiteral("show this trajectory"), QStringLiteral("KEY"));
    const QCommandLineOption annotator(QStringLiteral("annotator"),
                                       QStringLiteral("label as NAME in this run (default: the preferences' name)"),
                                       QStringLiteral("NAME"));
    const QCommandLineOption database(QStringLiteral("db"),
                                      QStringLiteral("label database: an SQLite file or postgresql://user@host:port/dbname "
                                                     "(password from PGPASSWORD or ~/.pgpass)"),
                                      QStringLiteral("DB"));
    const QCommandLineOption inspection(QStringLiteral("inspection"), QStringLiteral("start in inspection mode"));
    const QCommandLineOption theme(QStringLiteral("theme"), QStringLiteral("system, light or dark, for this run"),
                                   QStringLiteral("THEME"));
    const QCommandLineOption modelTab(QStringLiteral("model-tab"), QStringLiteral("with --screenshot: show the model panel"));
    const QCommandLineOption retrain(QStringLiteral("retrain"), QStringLiteral("with --screenshot: retrain once before saving"));
    const QCommandLineOption timestamp(QStringLiteral("timestamp"), QStringLiteral("with --screenshot: put the playhead at timestamp T"),
                                       QStringLiteral("T"));
    const QCommandLineOption featuresView(QStringLiteral("features-view"),
                                          QStringLiteral("show the features view also for a file with video (View > Features view)"));
    for (const QCommandLineOption *o : {&screenshot, &timeout, &trajectory, &annotator, &database, &inspection, &theme, &modelTab, &retrain,
                                        &timestamp, &featuresView})
        parser.addOption(*o);
    parser.process(app);

    applyTheme(parser.isSet(theme) ? parseTheme(parser.value(theme)) : WorkbenchSettings::theme().get());
    TextInputShortcutGuard::install(app);
    WorkbenchWindow window;
    if (parser.isSet(annotator))
        window.controller()->setAnnotatorOverride(parser.value(annotator));
    window.show();
    const QStringList files = parser.positionalArguments();
    const QString db = parser.value(database);
    bool opened = true;
    if (!files.isEmpty())
        opened = window.openDataset(files.first(), db);
    else if (!db.isEmpty())
        opened = window.openDatabase(db);
    if (parser.isSet(inspection))
        window.actions()->action(actions::viewInspection)->setChecked(true);
    if (opened && parser.isSet(featuresView))
        window.actions()->action(actions::viewFeatures)->setChecked(true);
    if (opened && !files.isEmpty() && parser.isSet(trajectory) && !parser.isSet(screenshot)) {
        const QString key = parser.value(trajectory);
        QTimer::singleShot(0, &window, [&window, key] { window.showTrajectory(key); });
    }
    if (parser.isSet(screenshot)) {
        if (!opened || files.isEmpty()) {
            std::fprintf(stderr, "failurespot: --screenshot needs a FILE that opens\n");
            return 1;
        }
        const int at = parser.isSet(timestamp) ? parser.value(timestamp).toInt() : -1;
        scheduleScreenshot(window, parser.value(screenshot), parser.value(trajectory), at, parser.isSet(retrain), parser.isSet(modelTab));
        // Not ready in time (a dataset that cannot be trained on, say): save what the window
        // shows anyway, so the state can be seen, and report it with exit status 2.
        QTimer::singleShot(parser.value(timeout).toInt() * 1000, &window, [&window, out = parser.value(screenshot)] {
            std::fprintf(stderr, "failurespot: the window was not ready in time; saving it as it is\n");
            window.grab().save(out);
            QApplication::exit(2);
        });
    }
    return app.exec();
}
