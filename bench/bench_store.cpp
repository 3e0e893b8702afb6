// Label store benchmarks: the time one save takes (validated, logged with its event, durable:
// WAL + synchronous=FULL, so it includes an fsync) and the time to load the queue and every
// annotation of a 5,000-trajectory project. Databases are created under argv[1] (default:
// ./bench-data): the disk matters here, so it should be the build disk, not a tmpfs.
#include "benchutil.h"

#include "store/labelstore.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>

using namespace failurespot;

namespace {

Annotation failureLabel(const QString &dataset, const QString &trajectory, int tDev)
{
    Annotation a;
    a.dataset = dataset;
    a.trajectory = trajectory;
    a.annotator = QStringLiteral("bench");
    a.outcome = Outcome::Failure;
    a.status = AnnotationStatus::Labeled;
    a.tDev = tDev;
    a.failureMode = QStringLiteral("drop");
    a.note = QStringLiteral("gripper opens early");
    return a;
}

std::vector<TrajectoryRecord> trajectories(int n)
{
    std::vector<TrajectoryRecord> out;
    for (int k = 0; k < n; ++k)
        out.push_back({QStringLiteral("traj-%1").arg(k, 5, 10, QLatin1Char('0')), k % 20, QStringLiteral("task %1").arg(k % 20), 400, false});
    return out;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QString folder = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("bench-data");
    QDir().mkpath(folder);
    try {
        // Saves: a fresh database each run so the numbers do not depend on earlier runs.
        const QString savePath = QDir(folder).filePath(QStringLiteral("bench-store-save.db"));
        for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
            QFile::remove(savePath + suffix);
        {
            LabelStore store(savePath);
            const QString dataset = QStringLiteral("fp-bench-save");
            store.registerDataset(dataset, QStringLiteral("/data/bench.h5"), QStringLiteral("pi0"), trajectories(100));
            const double saveMs = medianMs(300, [&](int r) {
                store.save(failureLabel(dataset, QStringLiteral("traj-%1").arg(r % 100, 5, 10, QLatin1Char('0')), r % 400));
            });
            printResult("store save_ms", saveMs, "ms", "< 5 ms");
        }

        // Loads: 5,000 trajectories with one annotation each, built once and reused.
        const QString loadPath = QDir(folder).filePath(QStringLiteral("bench-store-5000.db"));
        const QString dataset = QStringLiteral("fp-bench-5000");
        LabelStore store(loadPath);
        if (store.annotations(dataset).size() != 5000) {
            const std::vector<TrajectoryRecord> records = trajectories(5000);
            store.registerDataset(dataset, QStringLiteral("/data/bench-5000.h5"), QStringLiteral("pi0"), records);
            // Through the real save path, 5,000 fsyncs would take a minute; this fills the
            // same rows in one transaction on a connection of its own, once.
            const QString name = QStringLiteral("bench-fill");
            {
                QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
                db.setDatabaseName(loadPath);
                db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000"));
                if (!db.open() || !db.transaction())
                    throw std::runtime_error("cannot open the benchmark database for filling");
                QSqlQuery q(db);
                q.prepare(QStringLiteral("INSERT OR REPLACE INTO annotations (trajectory_id, annotator, outcome, t_dev, t_rec, status, note, "
                                         "failure_mode, seconds_spent, source, created_at, updated_at) "
                                         "SELECT t.id, 'bench', 'failure', 10 + t.id % 300, NULL, 'labeled', 'gripper opens early', 'drop', "
                                         "12.5, 'human', '2026-01-01T00:00:00.000Z', '2026-01-01T00:00:00.000Z' "
                                         "FROM trajectories t JOIN datasets d ON d.id = t.dataset_id WHERE d.fingerprint = ?"));
                q.addBindValue(dataset);
                if (!q.exec() || !db.commit())
                    throw std::runtime_error("cannot fill the benchmark database");
                db.close();
            }
            QSqlDatabase::removeDatabase(name);
        }
        size_t loaded = 0;
        const double loadMs = medianMs(11, [&](int) {
            const std::vector<TrajectoryRecord> queue = store.trajectories(dataset);
            const std::vector<Annotation> all = store.annotations(dataset);
            loaded = queue.size() + all.size();
        });
        if (loaded != 10000) {
            std::fprintf(stderr, "expected 5000 trajectories and 5000 annotations, loaded %zu rows\n", loaded);
            return 1;
        }
        printResult("store load_5000_ms", loadMs, "ms", "< 200 ms");
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
