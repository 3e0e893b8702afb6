#include "cliprogress.h"

#include "command.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace failurespot::cli {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int)
{
    g_interrupted.store(true);
}

} // namespace

CliProgress::CliProgress(const QString &command)
    : m_command(command)
    , m_terminal(isatty(STDERR_FILENO))
{
    g_interrupted.store(false);
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    m_clock.start();
}

CliProgress::~CliProgress()
{
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

ProgressCallback CliProgress::callback()
{
    return [this](long long done, long long total, const QString &label) {
        return report(done, total, label);
    };
}

bool CliProgress::report(long long done, long long total, const QString &label)
{
    const qint64 now = m_clock.elapsed();
    const qint64 interval = m_terminal ? 100 : 2000;
    if (done == total || m_lastPrint < 0 || now - m_lastPrint >= interval) {
        m_lastPrint = now;
        const double percent = total > 0 ? 100.0 * double(done) / double(total) : 0.0;
        err() << (m_terminal ? "\r" : "")
              << QStringLiteral("%1: %2 %3/%4 (%5 %), %6 s")
                     .arg(m_command, label)
                     .arg(done)
                     .arg(total)
                     .arg(percent, 0, 'f', 1)
                     .arg(double(now) / 1000.0, 0, 'f', 1)
              << (m_terminal ? "" : "\n");
        err().flush();
        m_printed = true;
    }
    return !g_interrupted.load();
}

void CliProgress::finish()
{
    if (m_printed && m_terminal)
        err() << Qt::endl;
}

} // namespace failurespot::cli
