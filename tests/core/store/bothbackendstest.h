#pragma once

#include "pgtestserver.h"

#include <QTemporaryDir>
#include <QTest>

#include <memory>

// The base of the store suites that run every test once per backend (the global rows
// "sqlite" and "postgresql" of initTestCase_data): one throwaway PostgreSQL server per
// executable; a PostgreSQL row is skipped with the reason when no server can be started.
class BothBackendsTest : public QObject
{
    Q_OBJECT

protected:
    QTemporaryDir m_dir;
    std::unique_ptr<PgTestServer> m_server;
    bool m_postgres = false; // the current global row

    // A new, empty database of the current backend: a file in m_dir, or a database on the
    // suite's server.
    QString freshLocation()
    {
        ++m_freshLocations;
        if (!m_postgres)
            return m_dir.filePath(QStringLiteral("labels%1.db").arg(m_freshLocations));
        const QString url = m_server->createDatabase(QStringLiteral("t%1").arg(m_freshLocations));
        if (url.isEmpty())
            qFatal("%s", qPrintable(m_server->error()));
        return url;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_server = std::make_unique<PgTestServer>();
    }

    void initTestCase_data()
    {
        QTest::addColumn<bool>("postgres");
        QTest::newRow("sqlite") << false;
        QTest::newRow("postgresql") << true;
    }

    void init()
    {
        QFETCH_GLOBAL(bool, postgres);
        m_postgres = postgres;
        if (m_postgres && !m_server->isRunning())
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL test server: %1").arg(m_server->error())));
    }

private:
    int m_freshLocations = 0;
};
