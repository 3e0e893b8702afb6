#include "clirunner.h"
#include "pgtestserver.h"
#include "testfiles.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

// `failurespot-cli labels migrate` as a lab moving to team mode runs it: a SQLite project to
// PostgreSQL and back, with exports byte-identical, and the refusals that protect a target.
class TestCliMigrate : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<PgTestServer> m_server;
    QString m_sample;

    static CliResult labels(const QStringList &arguments) { return runCli(QStringList{QStringLiteral("labels")} + arguments); }
    QString path(const char *name) const { return m_dir.filePath(QLatin1String(name)); }
    static QByteArray readAll(const QString &file)
    {
        QFile f(file);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }
    static CliResult exportJson(const QString &db, const QString &file)
    {
        return labels({QStringLiteral("export"), db, QStringLiteral("--format"), QStringLiteral("json"), QStringLiteral("-o"), file});
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        FS_START_PG_TEST_SERVER_OR_SKIP(m_server);
        m_sample = testfiles::writeSample(path("sample.h5"), testfiles::makeSample());
    }

    void sqliteToPostgresAndBack()
    {
        const QString first = path("first.db"), back = path("back.db");
        const QString server = m_server->createDatabase(QStringLiteral("team"));
        CliResult r = labels({QStringLiteral("import"), first, QStringLiteral("--from-ground-truth"), m_sample});
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(exportJson(first, path("first.json")).code, 0);

        r = labels({QStringLiteral("migrate"), QStringLiteral("--from"), first, QStringLiteral("--to"), server});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(r.err.contains("copied"), r.err.constData());
        // Every command that reads a database takes the URL as well.
        r = exportJson(server, path("server.json"));
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(readAll(path("server.json")), readAll(path("first.json")));
        QCOMPARE(labels({QStringLiteral("agreement"), server, QStringLiteral("--json")}).code, 0);

        r = labels({QStringLiteral("migrate"), QStringLiteral("--from"), server, QStringLiteral("--to"), back});
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(exportJson(back, path("back.json")).code, 0);
        QCOMPARE(readAll(path("back.json")), readAll(path("first.json")));
    }

    void refusesANonEmptyTargetUnlessForced()
    {
        const QString source = path("source.db");
        const QString server = m_server->createDatabase(QStringLiteral("occupied"));
        QCOMPARE(labels({QStringLiteral("import"), source, QStringLiteral("--from-ground-truth"), m_sample}).code, 0);
        QCOMPARE(labels({QStringLiteral("migrate"), QStringLiteral("--from"), source, QStringLiteral("--to"), server}).code, 0);
        CliResult r = labels({QStringLiteral("migrate"), QStringLiteral("--from"), source, QStringLiteral("--to"), server});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("not empty") && r.err.contains("--force"), r.err.constData());
        r = labels({QStringLiteral("migrate"), QStringLiteral("--from"), source, QStringLiteral("--to"), server, QStringLiteral("--force")});
        QVERIFY2(r.code == 0, r.err.constData());
    }

    void refusesBadLocations_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("words");
        QTest::newRow("password in the URL") << "source.db" << "postgresql://ann:hunter2@localhost/team" << "PGPASSWORD";
        QTest::newRow("missing source file") << "nope.db" << "target.db" << "no such label database";
        QTest::newRow("missing server database") << "source.db" << "SERVER:no_such_db" << "no_such_db";
    }
    void refusesBadLocations()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, words);
        const auto resolve = [&](const QString &l) {
            return l.startsWith(QLatin1String("SERVER:")) ? m_server->urlOf(l.mid(7)) : l.contains(u':') ? l : m_dir.filePath(l);
        };
        if (!QFile::exists(path("source.db")))
            QCOMPARE(labels({QStringLiteral("import"), path("source.db"), QStringLiteral("--from-ground-truth"), m_sample}).code, 0);
        const CliResult r = labels({QStringLiteral("migrate"), QStringLiteral("--from"), resolve(from), QStringLiteral("--to"), resolve(to)});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(words.toUtf8()), r.err.constData());
        QVERIFY2(!r.err.contains("hunter2"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliMigrate)
#include "tst_climigrate.moc"
