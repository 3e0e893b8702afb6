#include "pgtestserver.h"
#include "store/labelstore.h"
#include "store/storebackend.h"
#include "store/storeerror.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <map>
#include <memory>

using namespace failurespot;

// A team at work: annotator processes (teamworker.cpp) loop nextForAnnotator -> save against
// one database, on PostgreSQL each as its own login with the annotator role. Afterwards every label a worker acknowledged is in the store with its value,
// nothing else is, and no trajectory has more finished labels than its places. The fault test
// restarts the PostgreSQL server mid-run: the labels kept during the outage are written after
// the reconnect. Durations: FS_TEAMLOAD_SECONDS (PostgreSQL, default 12),
// FS_TEAMLOAD_SQLITE_SECONDS (default 6, a comparison) and FS_TEAMLOAD_FAULT_SECONDS (default
// 8), short so the suite stays a small part of scripts/test: the invariants hold from the first
// seconds on, and the longer runs behind docs/performance.md set the variables;
// FS_TEAMLOAD_WORKERS (default 20) for experiments.
class TestTeamLoad : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<PgTestServer> m_server;
    const QString m_dataset = QStringLiteral("fp-load");
    int m_run = 0;

    struct Outcome
    {
        qint64 saves = 0, resaved = 0, unsaved = 0, outages = 0;
        std::vector<qint64> latencyUs, searchUs;
        // Labels saved by the test itself: (trajectory, annotator) -> "outcome t_dev t_rec".
        std::map<std::pair<QString, QString>, QString> ownLabels;
    };

    static double seconds(const char *variable, double fallback)
    {
        bool ok = false;
        const double v = qEnvironmentVariable(variable).toDouble(&ok);
        return ok && v > 0 ? v : fallback;
    }

    static QStringList lines(const QString &file)
    {
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly))
            return {};
        return QString::fromUtf8(f.readAll()).split(u'\n', Qt::SkipEmptyParts);
    }

    static qint64 percentile(std::vector<qint64> v, double p)
    {
        if (v.empty())
            return -1;
        const size_t k = std::min(v.size() - 1, size_t(p * double(v.size())));
        std::nth_element(v.begin(), v.begin() + long(k), v.end());
        return v[k];
    }

    // Registers `trajectories` (every third failed, every third succeeded, the rest unknown),
    // runs `workers` teamworkers for `duration` s, calls `during` halfway, and checks the store.
    void runTeam(const QString &location, int trajectories, int workers, double duration, bool resilient,
                 const std::function<void()> &during, Outcome *out)
    {
        ++m_run;
        {
            LabelStore store(location);
            std::vector<TrajectoryRecord> records;
            for (int k = 0; k < trajectories; ++k)
                records.push_back({QStringLiteral("traj-%1").arg(k), 0, QStringLiteral("task"), 50,
                                   k % 3 == 2 ? std::nullopt : std::optional<bool>(k % 3 == 1)});
            store.registerDataset(m_dataset, QStringLiteral("/data/load.h5"), QStringLiteral("pi0"), records);
        }
        // Roles on: on PostgreSQL each worker connects as its own login holding the annotator
        // role, so every save goes through the server's checks (schema step 6).
        const auto workerLocation = [&](const QString &annotator) {
            if (!StoreBackend::isServerLocation(location))
                return location;
            const bool made = m_server->execute(QStringLiteral("postgres"),
                                                {QStringLiteral("DO $$ BEGIN IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = '%1') "
                                                                "THEN CREATE ROLE %1 LOGIN; END IF; END $$").arg(annotator)});
            if (!made)
                qFatal("%s", qPrintable(m_server->error()));
            LabelStore(location).grantRole(annotator, TeamRole::Annotator);
            return location + QStringLiteral("&user=") + annotator;
        };
        std::vector<std::unique_ptr<QProcess>> processes;
        for (int w = 0; w < workers; ++w) {
            auto p = std::make_unique<QProcess>();
            p->setStandardOutputFile(m_dir.filePath(QStringLiteral("run%1-worker%2.txt").arg(m_run).arg(w)));
            p->setProcessChannelMode(QProcess::MergedChannels);
            QStringList args{workerLocation(QStringLiteral("ann%1").arg(w)), m_dataset, QStringLiteral("ann%1").arg(w), QString::number(duration),
                             QString::number(1000 * m_run + w)};
            if (resilient)
                args << QStringLiteral("resilient");
            p->start(QStringLiteral(FS_TEAM_WORKER), args);
            QVERIFY2(p->waitForStarted(5000), qPrintable(p->errorString()));
            processes.push_back(std::move(p));
        }
        if (during) {
            QTest::qWait(int(duration * 500));
            during();
        }
        std::map<std::pair<QString, QString>, QString> expected = out->ownLabels;
        for (int w = 0; w < workers; ++w) {
            QProcess &p = *processes[size_t(w)];
            QVERIFY2(p.waitForFinished(int(duration * 1000) + 90000), "a worker did not finish");
            const QString annotator = QStringLiteral("ann%1").arg(w);
            const QStringList output = lines(m_dir.filePath(QStringLiteral("run%1-worker%2.txt").arg(m_run).arg(w)));
            QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
                     qPrintable(annotator + QStringLiteral(" failed: ") + output.filter(QStringLiteral("error")).mid(0, 5).join(u'\n')));
            QVERIFY2(!output.isEmpty() && output.last().startsWith(QStringLiteral("done ")), qPrintable(output.join(u'\n').right(2000)));
            QVERIFY2(output.last().contains(QStringLiteral(" errors=0 ")) && output.last().contains(QStringLiteral(" unsaved=0 ")),
                     qPrintable(annotator + u' ' + output.last()));
            QSet<QString> kept;
            for (const QString &line : output) {
                const QStringList f = line.split(u' ');
                if (f[0] == QLatin1String("ack") || f[0] == QLatin1String("resaved")) {
                    expected[{f[1], annotator}] = f.mid(2, 3).join(u' ');
                    if (f[0] == QLatin1String("ack")) {
                        ++out->saves;
                        out->latencyUs.push_back(f[5].toLongLong());
                        out->searchUs.push_back(f[6].toLongLong());
                    } else {
                        ++out->resaved;
                        kept.remove(f[1]);
                    }
                } else if (f[0] == QLatin1String("unsaved")) {
                    ++out->unsaved;
                    kept.insert(f[1]);
                }
            }
            QVERIFY2(kept.isEmpty(), qPrintable(QStringLiteral("%1 never saved its kept labels of %2").arg(annotator, kept.values().join(u' '))));
            const QString done = output.last();
            out->outages += done.section(QStringLiteral("outages="), 1).section(u' ', 0, 0).toLongLong();
        }
        LabelStore store(location);
        std::map<QString, int> finished;
        size_t matched = 0;
        for (const Annotation &a : store.annotations(m_dataset)) {
            const auto it = expected.find({a.trajectory, a.annotator});
            QVERIFY2(it != expected.end(), qPrintable(QStringLiteral("%1 of %2 was never acknowledged").arg(a.trajectory, a.annotator)));
            const QString stored = QStringLiteral("%1 %2 %3").arg(int(*a.outcome)).arg(a.tDev).arg(a.tRec);
            QVERIFY2(stored == it->second, qPrintable(QStringLiteral("%1 of %2: stored %3, acknowledged %4").arg(a.trajectory, a.annotator, stored, it->second)));
            ++matched;
            const int places = inAgreementOverlap(a.trajectory, kDefaultAgreementFraction) ? 2 : 1;
            QVERIFY2(++finished[a.trajectory] <= places, qPrintable(QStringLiteral("%1 has more than %2 finished labels").arg(a.trajectory).arg(places)));
        }
        QCOMPARE(matched, expected.size()); // every acknowledged label is there
        QVERIFY(out->saves > workers);      // the run did real work
    }

    void report(const char *what, int workers, double duration, const Outcome &o) const
    {
        qInfo("%s: %d workers x %.0f s: %lld saves (%.0f/s), save latency p50 %.2f ms, p99 %.2f ms; nextForAnnotator p50 %.2f ms, "
              "p99 %.2f ms; outages %lld, kept %lld, written after reconnecting %lld",
              what, workers, duration, o.saves, double(o.saves) / duration, double(percentile(o.latencyUs, 0.50)) / 1000.0,
              double(percentile(o.latencyUs, 0.99)) / 1000.0, double(percentile(o.searchUs, 0.50)) / 1000.0,
              double(percentile(o.searchUs, 0.99)) / 1000.0, o.outages, o.unsaved, o.resaved);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY2(QFile::exists(QStringLiteral(FS_TEAM_WORKER)), FS_TEAM_WORKER);
        m_server = std::make_unique<PgTestServer>();
    }

    void postgresTeam()
    {
        if (!m_server->isRunning())
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL test server: %1").arg(m_server->error())));
        const double duration = seconds("FS_TEAMLOAD_SECONDS", 12);
        const QString url = m_server->createDatabase(QStringLiteral("load"));
        QVERIFY(!url.isEmpty());
        const int workers = int(seconds("FS_TEAMLOAD_WORKERS", 20));
        Outcome o;
        runTeam(url, 30000, workers, duration, false, {}, &o);
        report("PostgreSQL team", workers, duration, o);
    }

    void sqliteTeam()
    {
        const double duration = seconds("FS_TEAMLOAD_SQLITE_SECONDS", 6);
        const int workers = int(seconds("FS_TEAMLOAD_WORKERS", 20));
        Outcome o;
        runTeam(m_dir.filePath(QStringLiteral("load.db")), 30000, workers, duration, false, {}, &o);
        report("SQLite team", workers, duration, o);
    }

    // The server restarts halfway through: workers see the outage, keep what they could not
    // save, and write it once the server is back. The parent's own save during the outage
    // fails as Io, is kept in unsaved() and lands after the restart.
    void postgresRestartMidRun()
    {
        if (!m_server->isRunning())
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL test server: %1").arg(m_server->error())));
        const QString url = m_server->createDatabase(QStringLiteral("fault"));
        QVERIFY(!url.isEmpty());
        Outcome o;
        bool restarted = false;
        const double duration = seconds("FS_TEAMLOAD_FAULT_SECONDS", 8);
        runTeam(url, 20000, 5, duration, true, [&] {
            LabelStore own(url);
            Annotation a;
            a.dataset = m_dataset;
            a.trajectory = QStringLiteral("traj-19999"); // far down the ranked list
            a.annotator = QStringLiteral("parent");
            a.status = AnnotationStatus::Labeled;
            a.outcome = failurespot::Outcome::CleanSuccess;
            QVERIFY(own.claim(m_dataset, a.trajectory, a.annotator).granted);
            QVERIFY2(m_server->stop(), qPrintable(m_server->error()));
            QVERIFY_THROWS_EXCEPTION(StoreError, own.save(a));
            QCOMPARE(own.unsaved().size(), size_t(1));
            QTest::qSleep(1500); // the workers run into the outage
            QVERIFY2(m_server->start(), qPrintable(m_server->error()));
            QCOMPARE(own.retryUnsaved().size(), size_t(1));
            QVERIFY(own.unsaved().empty());
            QVERIFY(own.find(m_dataset, a.trajectory, a.annotator));
            o.ownLabels[{a.trajectory, a.annotator}] = QStringLiteral("0 -1 -1");
            restarted = true;
        }, &o);
        QVERIFY(restarted);
        report("PostgreSQL restart mid-run", 5, duration, o);
        QVERIFY2(o.outages > 0, "no worker noticed the restart");
    }
};

QTEST_GUILESS_MAIN(TestTeamLoad)
#include "tst_teamload.moc"
