#pragma once

#include <QString>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

// A throwaway PostgreSQL server for tests: initdb into a temporary folder, listening only on a
// Unix socket in that folder (no TCP port, so parallel test runs never collide), trust
// authentication for a superuser named after the current OS user, stopped and removed in the
// destructor. Run as root, initdb and pg_ctl run as the `postgres` user (PostgreSQL refuses
// root). fsync is off: the tests kill clients, never the machine.
class PgTestServer
{
public:
    PgTestServer();
    ~PgTestServer();
    PgTestServer(const PgTestServer &) = delete;
    PgTestServer &operator=(const PgTestServer &) = delete;

    bool isRunning() const { return m_running; }
    // Why the server is not running (binaries missing, initdb failed...), for QSKIP/QFAIL.
    const QString &error() const { return m_error; }
    // The store location of the server's default database, "failurespot".
    QString url() const { return urlOf(QStringLiteral("failurespot")); }
    QString urlOf(const QString &database) const;
    // The same database as login `user` (a role made with execute("CREATE ROLE ... LOGIN")).
    QString urlAs(const QString &database, const QString &user) const { return urlOf(database) + QStringLiteral("&user=") + user; }
    // A new, empty database; returns its URL, or an empty string with error() set.
    QString createDatabase(const QString &name);
    // Runs `statements` as the superuser in `database`; false with error() set on the first
    // that fails (the role tests create logins and play an old administrator's grants).
    bool execute(const QString &database, const QStringList &statements);
    const QString &socketDir() const { return m_socketDir; }

    bool stop();
    bool start();
    bool restart() { return stop() && start(); }

private:
    bool runTool(const QString &tool, const QStringList &arguments);

    QTemporaryDir m_dir;
    QString m_bin, m_socketDir, m_dataDir, m_user;
    bool m_running = false;
    QString m_error;
};

// Starts a throwaway server into `server` (a std::unique_ptr<PgTestServer>) and skips the calling
// test function, naming why, when none can run on this machine. A macro because QSKIP returns
// from the function it is written in.
#define FS_START_PG_TEST_SERVER_OR_SKIP(server)                                                       \
    do {                                                                                               \
        (server) = std::make_unique<PgTestServer>();                                                   \
        if (!(server)->isRunning())                                                                    \
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL test server: %1").arg((server)->error())));   \
    } while (false)
