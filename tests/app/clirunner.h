#pragma once

#include <QByteArray>
#include <QProcess>
#include <QStringList>

// Runs the real failurespot-cli (its path comes from the FS_CLI compile definition) as a user
// would, and collects what it printed.
struct CliResult
{
    int code = -1; // -1: did not finish in time
    QByteArray out, err;
};

inline CliResult runCli(const QStringList &arguments, int timeoutMs = 120000,
                        const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment())
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(FS_CLI), arguments);
    if (!process.waitForFinished(timeoutMs))
        return {};
    return {process.exitCode(), process.readAllStandardOutput(), process.readAllStandardError()};
}
