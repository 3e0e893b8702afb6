#include "workbenchtestdata.h"

#include "projectopener.h"
#include "projectprompts.h"

#include "data/rolloutdataset.h"

#include <QDir>
#include <QFile>

#include <deque>

using namespace failurespot;
using namespace failurespot::testing;

namespace {

// Answers from a script and records what was asked and shown.
class ScriptedPrompts : public ProjectPrompts
{
public:
    std::deque<std::optional<QString>> urls, passwords;
    QStringList asked;
    QStringList errorTitles, errorTexts;

    std::optional<QString> askDatabaseUrl(const QString &suggested) override
    {
        asked << QStringLiteral("url:") + suggested;
        return next(urls);
    }
    std::optional<QString> askPassword() override
    {
        asked << QStringLiteral("password");
        return next(passwords);
    }
    void showError(const QString &title, const QString &text) override
    {
        errorTitles << title;
        errorTexts << text;
    }

private:
    static std::optional<QString> next(std::deque<std::optional<QString>> &answers)
    {
        if (answers.empty())
            return std::nullopt;
        std::optional<QString> a = answers.front();
        answers.pop_front();
        return a;
    }
};

} // namespace

// Opening a project without a window: a label database alone, the team database with and
// without a password to ask for, and every way the annotator can back out.
class TestProjectOpener : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QTemporaryDir m_home; // no ~/.pgpass unless a test writes one
    QString m_path;
    QString m_database; // holds m_path's dataset
    QByteArray m_savedHome;

private Q_SLOTS:
    void initTestCase()
    {
        m_savedHome = qgetenv("HOME");
        qputenv("HOME", QFile::encodeName(m_home.path()));
        useTestSettings(QStringLiteral("projectopener"));
        m_path = simulate(m_dir, 2, 6);
        m_database = m_dir.filePath(QStringLiteral("team.db"));
        WorkbenchSession(m_path, QStringLiteral("tester"), m_database);
    }

    void cleanupTestCase()
    {
        qputenv("HOME", m_savedHome);
    }

    void init()
    {
        qunsetenv("PGPASSWORD");
        QFile::remove(m_home.filePath(QStringLiteral(".pgpass")));
        WorkbenchSettings::teamDatabase().set(QStringLiteral("postgresql://last@host/db"));
    }

    void backingOutOpensNothing_data()
    {
        QTest::addColumn<std::optional<QString>>("url");
        QTest::addColumn<std::optional<QString>>("password");
        QTest::addColumn<QStringList>("asked");
        const QString suggested = QStringLiteral("url:postgresql://last@host/db");
        QTest::newRow("URL cancelled") << std::optional<QString>() << std::optional<QString>() << QStringList{suggested};
        QTest::newRow("URL blank") << std::optional<QString>(QStringLiteral("  ")) << std::optional<QString>() << QStringList{suggested};
        QTest::newRow("password cancelled") << std::optional<QString>(m_database) << std::optional<QString>()
                                            << QStringList{suggested, QStringLiteral("password")};
    }

    void backingOutOpensNothing()
    {
        QFETCH(std::optional<QString>, url);
        QFETCH(std::optional<QString>, password);
        QFETCH(QStringList, asked);
        WorkbenchController controller;
        ScriptedPrompts prompts;
        prompts.urls = {url};
        prompts.passwords = {password};
        ProjectOpener opener(&controller, &prompts);
        QVERIFY(!opener.connectToTeamDatabase());
        QCOMPARE(prompts.asked, asked);
        QVERIFY(prompts.errorTitles.isEmpty());
        QVERIFY(!controller.isOpen());
        QVERIFY(qEnvironmentVariableIsEmpty("PGPASSWORD"));
        QCOMPARE(WorkbenchSettings::teamDatabase().get(), QStringLiteral("postgresql://last@host/db"));
    }

    // libpq's own password sources make the question unnecessary; otherwise the answer goes
    // into this process's environment only, and the URL into the settings once it opened.
    void passwordAskedOnlyWithoutLibpqPassword_data()
    {
        QTest::addColumn<QString>("source"); // "", "env", "pgpass"
        QTest::addColumn<bool>("asks");
        QTest::newRow("neither") << QString() << true;
        QTest::newRow("PGPASSWORD set") << QStringLiteral("env") << false;
        QTest::newRow("~/.pgpass present") << QStringLiteral("pgpass") << false;
    }

    void passwordAskedOnlyWithoutLibpqPassword()
    {
        QFETCH(QString, source);
        QFETCH(bool, asks);
        if (source == QLatin1String("env"))
            qputenv("PGPASSWORD", "from-the-environment");
        if (source == QLatin1String("pgpass")) {
            QFile pgpass(m_home.filePath(QStringLiteral(".pgpass")));
            QVERIFY(pgpass.open(QIODevice::WriteOnly));
            pgpass.write("*:*:*:*:secret\n");
        }
        WorkbenchController controller;
        ScriptedPrompts prompts;
        prompts.urls = {QStringLiteral(" %1 ").arg(m_database)}; // trimmed
        prompts.passwords = {QStringLiteral("typed")};
        ProjectOpener opener(&controller, &prompts);
        QVERIFY(opener.connectToTeamDatabase());
        QCOMPARE(prompts.asked.contains(QStringLiteral("password")), asks);
        QCOMPARE(qgetenv("PGPASSWORD"), QByteArray(asks ? "typed" : source == QLatin1String("env") ? "from-the-environment" : ""));
        // No dataset was open: the database's own dataset, found on this machine.
        QVERIFY(controller.isOpen());
        QCOMPARE(controller.session()->datasetPath(), QFileInfo(m_path).absoluteFilePath());
        QCOMPARE(controller.session()->databasePath(), m_database);
        QCOMPARE(WorkbenchSettings::teamDatabase().get(), m_database);
    }

    // With a dataset open, connecting moves its labels' home: the same dataset, the new database.
    void connectingReopensTheOpenDataset()
    {
        qputenv("PGPASSWORD", "x");
        WorkbenchController controller;
        ScriptedPrompts prompts;
        ProjectOpener opener(&controller, &prompts);
        QVERIFY(opener.openDataset(m_path, m_dir.filePath(QStringLiteral("mine.db"))));
        const QString other = m_dir.filePath(QStringLiteral("elsewhere.db"));
        prompts.urls = {other};
        QVERIFY(opener.connectToTeamDatabase());
        QCOMPARE(controller.session()->datasetPath(), QFileInfo(m_path).absoluteFilePath());
        QCOMPARE(controller.session()->databasePath(), other);
    }

    void databaseWithoutItsDatasetNamesTheFingerprint()
    {
        const QString copy = m_dir.filePath(QStringLiteral("gone.h5"));
        QVERIFY(QFile::copy(m_path, copy));
        const QString db = m_dir.filePath(QStringLiteral("gone.db"));
        QString fingerprint;
        {
            WorkbenchSession s(copy, QStringLiteral("tester"), db);
            fingerprint = s.fingerprint();
        }
        QVERIFY(QFile::remove(copy));
        WorkbenchController controller;
        ScriptedPrompts prompts;
        QVERIFY(!ProjectOpener(&controller, &prompts).openDatabase(db));
        QCOMPARE(prompts.errorTitles, QStringList{QStringLiteral("No local dataset for this database")});
        QVERIFY2(prompts.errorTexts.first().contains(fingerprint) && prompts.errorTexts.first().contains(copy),
                 qPrintable(prompts.errorTexts.first()));
        QVERIFY(!controller.isOpen());
    }

    void unreadableDatabaseIsAnError()
    {
        const QString junk = writeNonDatabase(m_dir, QStringLiteral("junk.db"));
        QVERIFY(QFileInfo(junk).size() == 4096);
        WorkbenchController controller;
        ScriptedPrompts prompts;
        QVERIFY(!ProjectOpener(&controller, &prompts).openDatabase(junk));
        QCOMPARE(prompts.errorTitles, QStringList{QStringLiteral("Cannot open the label database")});
        QVERIFY(!controller.isOpen());
    }
};

QTEST_MAIN(TestProjectOpener)
#include "tst_projectopener.moc"
