#include "pgtestserver.h"

#include <QCollator>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include <pwd.h>
#include <unistd.h>

namespace {

// The newest installed server, e.g. /usr/lib/postgresql/15/bin (Debian's layout).
QString findBinaries()
{
    QStringList versions = QDir(QStringLiteral("/usr/lib/postgresql")).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
    QCollator numeric;
    numeric.setNumericMode(true);
    std::sort(versions.begin(), versions.end(), [&](const QString &a, const QString &b) { return numeric.compare(a, b) > 0; });
    for (const QString &v : versions) {
        const QString bin = QStringLiteral("/usr/lib/postgresql/%1/bin").arg(v);
        if (QFile::exists(bin + QStringLiteral("/initdb")) && QFile::exists(bin + QStringLiteral("/pg_ctl")))
            return bin;
    }
    return {};
}

} // namespace

PgTestServer::PgTestServer()
    : m_dir(QDir::tempPath() + QStringLiteral("/fspg-XXXXXX"))
{
    m_bin = findBinaries();
    if (m_bin.isEmpty()) {
        m_error = QStringLiteral("PostgreSQL server binaries not found under /usr/lib/postgresql/*/bin "
                                 "(install the postgresql package to run the PostgreSQL tests)");
        return;
    }
    if (!m_dir.isValid()) {
        m_error = QStringLiteral("cannot create a temporary folder: %1").arg(m_dir.errorString());
        return;
    }
    const passwd *me = ::getpwuid(::geteuid());
    m_user = me ? QString::fromLocal8Bit(me->pw_name) : QStringLiteral("postgres");
    m_socketDir = m_dir.path();
    m_dataDir = m_dir.filePath(QStringLiteral("data"));
    if (::geteuid() == 0) {
        const passwd *postgres = ::getpwnam("postgres");
        if (!postgres || ::chown(QFile::encodeName(m_socketDir).constData(), postgres->pw_uid, postgres->pw_gid) != 0) {
            m_error = QStringLiteral("running as root, but cannot hand %1 to the postgres user").arg(m_socketDir);
            return;
        }
    }
    if (!runTool(QStringLiteral("initdb"), {QStringLiteral("-D"), m_dataDir, QStringLiteral("-U"), m_user, QStringLiteral("-A"),
                                            QStringLiteral("trust"), QStringLiteral("-E"), QStringLiteral("UTF8"),
                                            QStringLiteral("--locale=C"), QStringLiteral("--no-sync")}))
        return;
    if (start() && createDatabase(QStringLiteral("failurespot")).isEmpty())
        stop();
}

PgTestServer::~PgTestServer()
{
    stop();
}

QString PgTestServer::urlOf(const QString &database) const
{
    return QStringLiteral("postgresql:///%1?host=%2").arg(database, m_socketDir);
}

bool PgTestServer::runTool(const QString &tool, const QStringList &arguments)
{
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    const QString program = m_bin + u'/' + tool;
    if (::geteuid() == 0)
        process.start(QStringLiteral("runuser"), QStringList{QStringLiteral("-u"), QStringLiteral("postgres"), QStringLiteral("--"), program} + arguments);
    else
        process.start(program, arguments);
    if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
        m_error = QStringLiteral("%1 failed: %2 %3").arg(tool, process.errorString(), QString::fromLocal8Bit(process.readAll()));
        process.kill();
        process.waitForFinished(1000);
        return false;
    }
    return true;
}

bool PgTestServer::start()
{
    if (m_running)
        return true;
    if (m_dataDir.isEmpty() || !QFile::exists(m_dataDir + QStringLiteral("/PG_VERSION")))
        return false;
    m_running = runTool(QStringLiteral("pg_ctl"),
                        {QStringLiteral("-D"), m_dataDir, QStringLiteral("-l"), m_dir.filePath(QStringLiteral("server.log")),
                         QStringLiteral("-w"), QStringLiteral("-t"), QStringLiteral("60"), QStringLiteral("-o"),
                         QStringLiteral("-c listen_addresses='' -k %1 -c fsync=off -c full_page_writes=off").arg(m_socketDir),
                         QStringLiteral("start")});
    return m_running;
}

bool PgTestServer::stop()
{
    if (!m_running)
        return true;
    // fast: disconnect clients and shut down cleanly, as an administrator restarting would.
    m_running = !runTool(QStringLiteral("pg_ctl"), {QStringLiteral("-D"), m_dataDir, QStringLiteral("-m"), QStringLiteral("fast"),
                                                     QStringLiteral("-w"), QStringLiteral("-t"), QStringLiteral("60"), QStringLiteral("stop")});
    return !m_running;
}

QString PgTestServer::createDatabase(const QString &name)
{
    // FILE_COPY is the quick way for a small template with fsync off.
    const bool ok = execute(QStringLiteral("postgres"), {QStringLiteral("DROP DATABASE IF EXISTS \"%1\"").arg(name),
                                                         QStringLiteral("CREATE DATABASE \"%1\" STRATEGY FILE_COPY").arg(name)});
    return ok ? urlOf(name) : QString();
}

bool PgTestServer::execute(const QString &database, const QStringList &statements)
{
    if (!m_running)
        return false;
    const QString connection = QStringLiteral("pgtestserver-admin");
    bool ok = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection);
        db.setHostName(m_socketDir);
        db.setUserName(m_user);
        db.setDatabaseName(database);
        db.setConnectOptions(QStringLiteral("options='-c client_min_messages=warning'"));
        if (!db.open()) {
            m_error = QStringLiteral("cannot connect to the test server: %1").arg(db.lastError().text());
        } else {
            QSqlQuery q(db);
            ok = true;
            for (const QString &statement : statements) {
                if (!q.exec(statement)) {
                    m_error = QStringLiteral("%1 failed: %2").arg(statement, q.lastError().text());
                    ok = false;
                    break;
                }
            }
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(connection);
    return ok;
}
