#pragma once

#include "data/progress.h"

#include <QElapsedTimer>
#include <QString>

namespace failurespot::cli {

// Progress on stderr (a single rewritten line on a terminal, a line every few seconds
// otherwise), and Ctrl+C turned into a cancel request so core work can stop cleanly and
// remove its partial output instead of being killed mid-write.
class CliProgress
{
public:
    explicit CliProgress(const QString &command);
    ~CliProgress();

    ProgressCallback callback();
    void finish();

private:
    bool report(long long done, long long total, const QString &label);

    QString m_command;
    QElapsedTimer m_clock;
    qint64 m_lastPrint = -1;
    bool m_terminal = false;
    bool m_printed = false;
};

} // namespace failurespot::cli
