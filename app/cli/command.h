#pragma once

#include <QString>
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <vector>

namespace failurespot::cli {

// One subcommand of failurespot-cli. `run` gets the arguments after the command name and
// returns the process exit code; it reports errors on stderr itself.
struct Command
{
    QString name;
    QString summary;
    std::function<int(const QStringList &arguments)> run;
};

const std::vector<Command> &commands();

QTextStream &out();
QTextStream &err();

// Exit codes shared by all commands.
enum ExitCode { Ok = 0, Failed = 1, Usage = 2 };

// Prints "failurespot-cli <command>: <message>" on stderr and returns Failed.
int fail(const QString &command, const QString &message);

// Declarations of the commands, each defined in its own file.
int runInspect(const QStringList &arguments);
int runConvert(const QStringList &arguments);
int runSimulate(const QStringList &arguments);
int runSignals(const QStringList &arguments);
int runTrain(const QStringList &arguments);
int runScore(const QStringList &arguments);
int runContactSheet(const QStringList &arguments);
int runSelect(const QStringList &arguments);
int runBand(const QStringList &arguments);
int runMetrics(const QStringList &arguments);
int runExperiment(const QStringList &arguments);
int runExperimentMerge(const QStringList &arguments); // "experiment merge"
int runLabels(const QStringList &arguments);
int runModes(const QStringList &arguments);
int runRealism(const QStringList &arguments);

} // namespace failurespot::cli
