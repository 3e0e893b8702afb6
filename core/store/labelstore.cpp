#include "labelstore.h"

#include "annotationcodec.h"
#include "schemamigrator.h"
#include "sqlitesupport.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QSqlError>
#include <QThread>

#include <set>
#include <thread>

namespace failurespot {

using namespace sql;

namespace {

std::atomic<int> g_storeSerial{0};

const QString kAnnotationColumns = QStringLiteral(
    "a.id, t.trajectory_key, a.outcome, a.t_dev, a.t_rec, a.status, a.annotator, a.note, a.failure_mode, "
    "a.seconds_spent, a.source, a.created_at, a.updated_at, d.fingerprint");

Annotation annotationFromRow(const QSqlQuery &q)
{
    Annotation a;
    a.id = q.value(0).toLongLong();
    a.trajectory = q.value(1).toString();
    if (!q.value(2).isNull())
        a.outcome = parseOutcome(q.value(2).toString());
    a.tDev = q.value(3).isNull() ? -1 : q.value(3).toInt();
    a.tRec = q.value(4).isNull() ? -1 : q.value(4).toInt();
    a.status = parseStatus(q.value(5).toString()).value_or(AnnotationStatus::Unlabeled);
    a.annotator = q.value(6).toString();
    a.note = q.value(7).toString();
    a.failureMode = q.value(8).toString();
    a.secondsSpent = q.value(9).toDouble();
    a.source = parseSource(q.value(10).toString()).value_or(AnnotationSource::Human);
    a.created = parseTime(q.value(11));
    a.updated = parseTime(q.value(12));
    a.dataset = q.value(13).toString();
    return a;
}

// A trajectories row read as (key, task_id, task, length, success) from column `first` on.
TrajectoryRecord recordFromRow(const QSqlQuery &q, int first)
{
    TrajectoryRecord t{q.value(first).toString(), q.value(first + 1).toInt(), q.value(first + 2).toString(),
                       q.value(first + 3).toInt(), std::nullopt};
    if (!q.value(first + 4).isNull())
        t.success = q.value(first + 4).toInt() != 0;
    return t;
}

QString jsonText(const QJsonObject &o)
{
    return o.isEmpty() ? QString() : QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

QJsonObject parseJson(const QVariant &v)
{
    return QJsonDocument::fromJson(v.toString().toUtf8()).object();
}

// QSQLITE binds a null QString as SQL NULL, which the NOT NULL text columns (path, policy,
// task) reject; callers such as saveUnsavedTo pass QString() for "no value".
QString nonNull(const QString &s)
{
    return s.isNull() ? QStringLiteral("") : s;
}

const QStringList &kFailureModes = failureModeNames();

} // namespace

QString defaultLabelDatabasePath(const QString &datasetPath)
{
    QString base = datasetPath;
    while (base.endsWith(u'/'))
        base.chop(1);
    return base + QStringLiteral(".labels.db");
}

LabelStore::LabelStore(const QString &path, int busyTimeoutMs)
    : m_path(path)
    , m_backend(StoreBackend::forLocation(path))
    , m_connectionPrefix(QStringLiteral("failurespot-store-%1-").arg(g_storeSerial.fetch_add(1)))
    , m_busyTimeoutMs(std::max(0, busyTimeoutMs))
    , m_work(*this)
{
    m_backend.checkLocation();
    QSqlDatabase db = connection();
    // Two processes creating the same new database race on the first migration; the loser
    // sees the winner's tables and simply re-reads the version.
    for (int attempt = 0;; ++attempt) {
        try {
            SchemaMigrator::migrate(db, m_path);
            break;
        } catch (const StoreError &) {
            if (attempt >= 3 || SchemaMigrator::currentVersion(db) == SchemaMigrator::latestVersion()) {
                if (SchemaMigrator::currentVersion(db) == SchemaMigrator::latestVersion())
                    break;
                throw;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
}

LabelStore::~LabelStore()
{
    std::lock_guard lock(m_mutex);
    // removeDatabase alone closes each connection (dropping the last handle deletes its
    // driver, which closes SQLite). QSqlDatabase::database() would refuse, with a warning, the
    // connections other threads created, so it is not used here.
    for (const QString &name : m_connections)
        QSqlDatabase::removeDatabase(name);
}

QSqlDatabase LabelStore::connection()
{
    // Keyed by a per-thread serial, not QThread::currentThreadId(): the system reuses the ids
    // of finished threads, and Qt hands a connection only to the thread that created it (any
    // other gets an invalid handle), so a new thread with a recycled id failed every query
    // with "database not open".
    static std::atomic<quint64> threadSerials{0};
    thread_local const quint64 threadSerial = threadSerials.fetch_add(1);
    const QString name = m_connectionPrefix + QString::number(threadSerial);
    if (QSqlDatabase::contains(name))
        return QSqlDatabase::database(name);
    QSqlDatabase db = m_backend.open(name, m_busyTimeoutMs);
    std::lock_guard lock(m_mutex);
    m_connections.push_back(name);
    return db;
}

int LabelStore::schemaVersion()
{
    QSqlDatabase db = connection();
    return SchemaMigrator::currentVersion(db);
}

template <typename Work>
auto LabelStore::writeTransaction(const QString &trajectory, Work &&work)
{
    QSqlDatabase db = connection();
    QElapsedTimer waited;
    waited.start();
    for (int attempt = 0;; ++attempt) {
        try {
            m_backend.beginWrite(db, m_path, trajectory);
            try {
                auto result = work(db);
                StoreBackend::commit(db, m_path, trajectory);
                return result;
            } catch (...) {
                StoreBackend::rollback(db);
                throw;
            }
        } catch (const StoreError &e) {
            // SQLite can report busy without waiting (a lock it cannot queue for), PostgreSQL a
            // lock timeout or serialization failure; retry those until the time budget is spent.
            if (e.kind() != StoreError::Busy || waited.elapsed() >= m_busyTimeoutMs)
                throw;
            std::this_thread::sleep_for(std::chrono::milliseconds(10 * (attempt + 1)));
        }
    }
}

void LabelStore::registerDataset(const QString &fingerprint, const QString &datasetPath, const QString &policy,
                                 const std::vector<TrajectoryRecord> &trajectories)
{
    writeTransaction(QString(), [&](QSqlDatabase &db) {
        QSqlQuery found = run(db, QStringLiteral("SELECT id FROM datasets WHERE fingerprint = ?"), {fingerprint}, m_path);
        qint64 id = 0;
        if (found.next()) {
            id = found.value(0).toLongLong();
            run(db, QStringLiteral("UPDATE datasets SET path = ? WHERE id = ?"), {nonNull(datasetPath), id}, m_path);
        } else {
            id = insertId(db, QStringLiteral("INSERT INTO datasets (fingerprint, path, policy, registered_at) VALUES (?, ?, ?, ?)"),
                          {fingerprint, nonNull(datasetPath), nonNull(policy), now()}, m_path);
        }
        QSqlQuery insert(db);
        insert.prepare(QStringLiteral("INSERT INTO trajectories (dataset_id, trajectory_key, task_id, task, length, success) "
                                      "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (dataset_id, trajectory_key) DO NOTHING"));
        for (const TrajectoryRecord &t : trajectories) {
            insert.addBindValue(id);
            insert.addBindValue(t.key);
            insert.addBindValue(t.taskId);
            insert.addBindValue(nonNull(t.task));
            insert.addBindValue(t.length);
            insert.addBindValue(t.success ? QVariant(int(*t.success)) : QVariant(QMetaType(QMetaType::Int)));
            if (!insert.exec())
                throw failure(db, insert, m_path, t.key);
        }
        return 0;
    });
}

std::vector<TrajectoryRecord> LabelStore::trajectories(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT t.trajectory_key, t.task_id, t.task, t.length, t.success FROM trajectories t "
                                         "JOIN datasets d ON d.id = t.dataset_id WHERE d.fingerprint = ? ORDER BY t.id"),
                      {fingerprint}, m_path);
    std::vector<TrajectoryRecord> out;
    while (q.next())
        out.push_back(recordFromRow(q, 0));
    return out;
}

QStringList LabelStore::datasets()
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT fingerprint FROM datasets ORDER BY id"), {}, m_path);
    QStringList out;
    while (q.next())
        out << q.value(0).toString();
    return out;
}

QString LabelStore::datasetPath(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT path FROM datasets WHERE fingerprint = ?"), {fingerprint}, m_path);
    return q.next() ? q.value(0).toString() : QString();
}

qint64 LabelStore::datasetId(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT id FROM datasets WHERE fingerprint = ?"), {fingerprint}, m_path);
    if (!q.next())
        throw StoreError(StoreError::NotFound, m_path, QString(), QStringLiteral("dataset"),
                         QStringLiteral("no dataset with fingerprint %1 in this database").arg(fingerprint));
    return q.value(0).toLongLong();
}

qint64 LabelStore::trajectoryId(const QString &fingerprint, const QString &trajectory, TrajectoryRecord *record)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT t.id, t.trajectory_key, t.task_id, t.task, t.length, t.success FROM trajectories t "
                                         "JOIN datasets d ON d.id = t.dataset_id WHERE d.fingerprint = ? AND t.trajectory_key = ?"),
                      {fingerprint, trajectory}, m_path, trajectory);
    if (!q.next())
        throw StoreError(StoreError::Validation, m_path, trajectory, QStringLiteral("trajectory"),
                         QStringLiteral("unknown trajectory in dataset %1").arg(fingerprint));
    if (record)
        *record = recordFromRow(q, 1);
    return q.value(0).toLongLong();
}

void LabelStore::validate(const Annotation &a, const TrajectoryRecord &t) const
{
    auto bad = [&](const char *field, const QString &message) {
        throw StoreError(StoreError::Validation, m_path, a.trajectory, QLatin1String(field), message);
    };
    if (a.annotator.trimmed().isEmpty())
        bad("annotator", QStringLiteral("every annotation needs an annotator"));
    if (a.status == AnnotationStatus::Labeled && !a.outcome)
        bad("outcome", QStringLiteral("a labeled trajectory needs an outcome (clean success, recovered or failure)"));
    if (a.tDev >= t.length || a.tDev < -1)
        bad("t_dev", QStringLiteral("%1 is outside [0, T = %2)").arg(a.tDev).arg(t.length));
    if (a.tRec >= t.length || a.tRec < -1)
        bad("t_rec", QStringLiteral("%1 is outside [0, T = %2)").arg(a.tRec).arg(t.length));
    if (a.tRec >= 0 && a.outcome != Outcome::Recovered)
        bad("t_rec", QStringLiteral("only a recovered success has a recovery time"));
    if (!kFailureModes.contains(a.failureMode) && !a.failureMode.isEmpty())
        bad("failure_mode", QStringLiteral("'%1' is not one of: %2").arg(a.failureMode, kFailureModes.join(QStringLiteral(", "))));
    if (!a.outcome)
        return;
    if (t.success && *t.success && *a.outcome == Outcome::Failure)
        bad("outcome", QStringLiteral("the rollout succeeded, so it cannot be labeled a failure"));
    if (t.success && !*t.success && *a.outcome != Outcome::Failure)
        bad("outcome", QStringLiteral("the rollout failed, so it can only be labeled a failure"));
    switch (*a.outcome) {
    case Outcome::CleanSuccess:
        if (a.tDev >= 0)
            bad("t_dev", QStringLiteral("a clean success has no failure onset"));
        if (!a.failureMode.isEmpty())
            bad("failure_mode", QStringLiteral("a clean success has no failure mode"));
        break;
    case Outcome::Recovered:
        if (a.tDev < 0 && a.status == AnnotationStatus::Labeled)
            bad("t_dev", QStringLiteral("a recovered success needs its failure onset"));
        if (a.tRec < 0 && a.status == AnnotationStatus::Labeled)
            bad("t_rec", QStringLiteral("a recovered success needs its recovery time"));
        if (a.tRec >= 0 && a.tRec <= a.tDev)
            bad("t_rec", QStringLiteral("t_rec = %1 must come after t_dev = %2").arg(a.tRec).arg(a.tDev));
        break;
    case Outcome::Failure:
        if (a.tDev < 0 && a.status == AnnotationStatus::Labeled)
            bad("t_dev", QStringLiteral("a failure needs its onset"));
        break;
    }
}

void LabelStore::applyState(qint64 trajectoryId, const QString &annotator, const QJsonObject &state)
{
    QSqlDatabase db = connection();
    if (state.isEmpty()) {
        run(db, QStringLiteral("DELETE FROM annotations WHERE trajectory_id = ? AND annotator = ?"), {trajectoryId, annotator}, m_path);
        return;
    }
    const Annotation a = annotationFromJson(state, m_path);
    const QString created = a.created.isValid() ? a.created.toString(Qt::ISODateWithMs) : now();
    run(db,
        QStringLiteral("INSERT INTO annotations (trajectory_id, annotator, outcome, t_dev, t_rec, status, note, failure_mode, "
                       "seconds_spent, source, created_at, updated_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
                       "ON CONFLICT (trajectory_id, annotator) DO UPDATE SET outcome = excluded.outcome, t_dev = excluded.t_dev, "
                       "t_rec = excluded.t_rec, status = excluded.status, note = excluded.note, failure_mode = excluded.failure_mode, "
                       "seconds_spent = excluded.seconds_spent, source = excluded.source, updated_at = excluded.updated_at"),
        {trajectoryId, annotator, a.outcome ? QVariant(outcomeName(*a.outcome)) : QVariant(QMetaType(QMetaType::QString)),
         nullableInt(a.tDev), nullableInt(a.tRec), statusName(a.status), a.note, nullableText(a.failureMode), a.secondsSpent,
         sourceName(a.source), created, a.updated.isValid() ? a.updated.toString(Qt::ISODateWithMs) : now()},
        m_path, a.trajectory);
}

Annotation LabelStore::writeOne(QSqlDatabase &db, qint64 tid, const Annotation &input, bool keepTimes)
{
    const std::optional<Annotation> before = find(input.dataset, input.trajectory, input.annotator);
    Annotation stored = input;
    const QDateTime at = QDateTime::currentDateTimeUtc();
    if (!keepTimes || !stored.created.isValid())
        stored.created = before ? before->created : at;
    if (!keepTimes || !stored.updated.isValid())
        stored.updated = at;
    const QJsonObject after = annotationToJson(stored);
    applyState(tid, input.annotator, after);
    run(db, QStringLiteral("INSERT INTO events (trajectory_id, annotator, kind, before_json, after_json, at) VALUES (?, ?, 'save', ?, ?, ?)"),
        {tid, input.annotator, jsonText(before ? annotationToJson(*before) : QJsonObject()), jsonText(after), now()}, m_path,
        input.trajectory);
    // A new change ends the redo chain, as in every editor.
    run(db, QStringLiteral("UPDATE events SET redoable = 0 WHERE annotator = ? AND undone = 1"), {input.annotator}, m_path);
    // Labeled, skipped or flagged: the annotator is done with it, so their lease ends.
    if (stored.status != AnnotationStatus::Unlabeled)
        run(db, QStringLiteral("DELETE FROM claims WHERE trajectory_id = ? AND annotator = ?"), {tid, input.annotator}, m_path,
            input.trajectory);
    stored.id = find(input.dataset, input.trajectory, input.annotator)->id;
    return stored;
}

Annotation LabelStore::save(const Annotation &input)
{
    return saveAll({input}, false).front();
}

std::vector<Annotation> LabelStore::saveAll(const std::vector<Annotation> &inputs, bool keepTimes)
{
    try {
        return writeAll(inputs, keepTimes);
    } catch (const StoreError &e) {
        if (e.kind() == StoreError::ReadOnly || e.kind() == StoreError::Io || e.kind() == StoreError::Busy) {
            std::lock_guard lock(m_mutex);
            m_unsaved.insert(m_unsaved.end(), inputs.begin(), inputs.end());
        }
        throw;
    }
}

std::vector<Annotation> LabelStore::retryUnsaved()
{
    std::vector<Annotation> pending, stored;
    {
        std::lock_guard lock(m_mutex);
        pending.swap(m_unsaved);
    }
    size_t k = 0;
    try {
        for (; k < pending.size(); ++k)
            stored.push_back(writeAll({pending[k]}, false).front());
    } catch (...) {
        // Ahead of anything kept meanwhile by other threads: the list stays oldest first.
        std::lock_guard lock(m_mutex);
        m_unsaved.insert(m_unsaved.begin(), pending.begin() + long(k), pending.end());
        throw;
    }
    return stored;
}

std::vector<Annotation> LabelStore::writeAll(const std::vector<Annotation> &inputs, bool keepTimes)
{
    // Everything is validated before anything is written, and all of it is written in one
    // transaction: a batch lands whole or not at all.
    std::vector<qint64> ids;
    for (const Annotation &a : inputs) {
        TrajectoryRecord record;
        ids.push_back(trajectoryId(a.dataset, a.trajectory, &record));
        validate(a, record);
    }
    return writeTransaction(inputs.size() == 1 ? inputs.front().trajectory : QString(), [&](QSqlDatabase &db) {
        std::vector<Annotation> stored;
        std::set<QString> changed;
        for (size_t k = 0; k < inputs.size(); ++k) {
            stored.push_back(writeOne(db, ids[k], inputs[k], keepTimes));
            changed.insert(inputs[k].dataset);
        }
        for (const QString &fingerprint : changed)
            StoreBackend::notifyChanged(db, fingerprint, m_path);
        return stored;
    });
}

std::optional<Annotation> LabelStore::find(const QString &fingerprint, const QString &trajectory, const QString &annotator)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db,
                      QStringLiteral("SELECT %1 FROM annotations a JOIN trajectories t ON t.id = a.trajectory_id "
                                     "JOIN datasets d ON d.id = t.dataset_id WHERE d.fingerprint = ? AND t.trajectory_key = ? AND a.annotator = ?")
                          .arg(kAnnotationColumns),
                      {fingerprint, trajectory, annotator}, m_path, trajectory);
    if (!q.next())
        return std::nullopt;
    return annotationFromRow(q);
}

std::vector<Annotation> LabelStore::annotations(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT %1 FROM annotations a JOIN trajectories t ON t.id = a.trajectory_id "
                             "JOIN datasets d ON d.id = t.dataset_id WHERE d.fingerprint = ? ORDER BY t.id, a.annotator")
                  .arg(kAnnotationColumns));
    q.addBindValue(fingerprint);
    if (!q.exec())
        throw failure(db, q, m_path, QString());
    std::vector<Annotation> out;
    while (q.next())
        out.push_back(annotationFromRow(q));
    return out;
}

std::optional<UndoResult> LabelStore::revert(const QString &annotator, bool redo)
{
    return writeTransaction(QString(), [&](QSqlDatabase &db) -> std::optional<UndoResult> {
        // Undo: the annotator's latest change still in effect. Redo: the change their latest
        // undo reverted, if nothing new happened since.
        QSqlQuery target = redo
            ? run(db, QStringLiteral("SELECT t.id, t.trajectory_id, t.after_json FROM events u JOIN events t ON t.id = u.reverts "
                                     "WHERE u.annotator = ? AND u.kind = 'undo' AND t.undone = 1 AND t.redoable = 1 ORDER BY u.id DESC LIMIT 1"),
                  {annotator}, m_path)
            : run(db, QStringLiteral("SELECT id, trajectory_id, before_json FROM events WHERE annotator = ? AND kind = 'save' AND undone = 0 "
                                     "ORDER BY id DESC LIMIT 1"),
                  {annotator}, m_path);
        if (!target.next())
            return std::nullopt;
        const qint64 eventId = target.value(0).toLongLong(), tid = target.value(1).toLongLong();
        const QJsonObject state = parseJson(target.value(2));
        QSqlQuery key = run(db, QStringLiteral("SELECT t.trajectory_key, d.fingerprint FROM trajectories t JOIN datasets d ON d.id = t.dataset_id WHERE t.id = ?"),
                            {tid}, m_path);
        key.next();
        UndoResult result{key.value(1).toString(), key.value(0).toString(), std::nullopt};
        const std::optional<Annotation> current = find(result.dataset, result.trajectory, annotator);
        applyState(tid, annotator, state);
        run(db, QStringLiteral("UPDATE events SET undone = ? WHERE id = ?"), {redo ? 0 : 1, eventId}, m_path);
        run(db, QStringLiteral("INSERT INTO events (trajectory_id, annotator, kind, before_json, after_json, at, reverts) VALUES (?, ?, ?, ?, ?, ?, ?)"),
            {tid, annotator, redo ? QStringLiteral("redo") : QStringLiteral("undo"), jsonText(current ? annotationToJson(*current) : QJsonObject()),
             jsonText(state), now(), eventId},
            m_path);
        result.state = find(result.dataset, result.trajectory, annotator);
        StoreBackend::notifyChanged(db, result.dataset, m_path);
        return result;
    });
}

std::optional<UndoResult> LabelStore::undo(const QString &annotator)
{
    return revert(annotator, false);
}

std::optional<UndoResult> LabelStore::redo(const QString &annotator)
{
    return revert(annotator, true);
}

std::vector<StoreEvent> LabelStore::events(const QString &fingerprint, const QString &trajectory)
{
    return queryEvents(fingerprint, trajectory, 0);
}

std::vector<StoreEvent> LabelStore::eventsSince(const QString &fingerprint, qint64 afterId)
{
    return queryEvents(fingerprint, QString(), std::max<qint64>(0, afterId));
}

qint64 LabelStore::latestEventId(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    // Walks events backwards by primary key and stops at the first of this dataset: with one
    // dataset per database (the usual case) that is the last row. The dataset test is a
    // subquery per event on purpose: as a join, PostgreSQL (with stale statistics) hashed every
    // trajectory of the dataset first, 10 ms at 30,000 trajectories instead of 0.1 ms.
    QSqlQuery q = run(db,
                      QStringLiteral("SELECT e.id FROM events e WHERE (SELECT t.dataset_id FROM trajectories t WHERE t.id = e.trajectory_id) = "
                                     "(SELECT id FROM datasets WHERE fingerprint = ?) ORDER BY e.id DESC LIMIT 1"),
                      {fingerprint}, m_path);
    return q.next() ? q.value(0).toLongLong() : 0;
}

std::vector<StoreEvent> LabelStore::queryEvents(const QString &fingerprint, const QString &trajectory, qint64 afterId)
{
    QSqlDatabase db = connection();
    // The whole log (events) is read through the dataset's trajectories; the tail
    // (eventsSince, polled) from the events after the id, each checked by a subquery, for the
    // reason given in latestEventId.
    QSqlQuery q = afterId > 0
        ? run(db,
              QStringLiteral("SELECT e.id, t.trajectory_key, e.annotator, e.kind, e.before_json, e.after_json, e.at, e.undone FROM events e "
                             "JOIN trajectories t ON t.id = e.trajectory_id WHERE e.id > ? AND "
                             "(SELECT x.dataset_id FROM trajectories x WHERE x.id = e.trajectory_id) = (SELECT id FROM datasets WHERE fingerprint = ?) "
                             "ORDER BY e.id"),
              {afterId, fingerprint}, m_path)
        : run(db,
              QStringLiteral("SELECT e.id, t.trajectory_key, e.annotator, e.kind, e.before_json, e.after_json, e.at, e.undone FROM events e "
                             "JOIN trajectories t ON t.id = e.trajectory_id JOIN datasets d ON d.id = t.dataset_id "
                             "WHERE d.fingerprint = ? AND (coalesce(?, '') = '' OR t.trajectory_key = ?) ORDER BY e.id"),
              {fingerprint, trajectory, trajectory}, m_path);
    std::vector<StoreEvent> out;
    while (q.next())
        out.push_back(StoreEvent{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString(),
                                 parseJson(q.value(4)), parseJson(q.value(5)), parseTime(q.value(6)), q.value(7).toInt() != 0});
    return out;
}

qint64 LabelStore::addModelVersion(const ModelVersion &m)
{
    const qint64 dataset = m.dataset.isEmpty() ? 0 : datasetId(m.dataset);
    return writeTransaction(QString(), [&](QSqlDatabase &db) {
        return insertId(db, QStringLiteral("INSERT INTO model_versions (dataset_id, kind, parent_id, config_json, metrics_json, file_path, created_at) "
                                           "VALUES (?, ?, ?, ?, ?, ?, ?)"),
                   {dataset ? QVariant(dataset) : QVariant(QMetaType(QMetaType::LongLong)), m.kind,
                    m.parent ? QVariant(m.parent) : QVariant(QMetaType(QMetaType::LongLong)),
                    QString::fromUtf8(QJsonDocument(m.config).toJson(QJsonDocument::Compact)),
                    QString::fromUtf8(QJsonDocument(m.metrics).toJson(QJsonDocument::Compact)),
                    nonNull(m.filePath), now()},
                   m_path);
    });
}

std::vector<ModelVersion> LabelStore::modelVersions(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT m.id, m.kind, m.parent_id, m.config_json, m.metrics_json, m.file_path, m.created_at "
                                         "FROM model_versions m JOIN datasets d ON d.id = m.dataset_id WHERE d.fingerprint = ? ORDER BY m.id"),
                      {fingerprint}, m_path);
    std::vector<ModelVersion> out;
    while (q.next())
        out.push_back(ModelVersion{q.value(0).toLongLong(), fingerprint, q.value(1).toString(), q.value(2).toLongLong(),
                                   parseJson(q.value(3)), parseJson(q.value(4)), q.value(5).toString(), parseTime(q.value(6))});
    return out;
}

qint64 LabelStore::addRound(const SelectionRound &r)
{
    const qint64 dataset = datasetId(r.dataset);
    std::vector<qint64> ids;
    for (const auto &[key, u] : r.queue)
        ids.push_back(trajectoryId(r.dataset, key));
    return writeTransaction(QString(), [&](QSqlDatabase &db) {
        const qint64 id = insertId(db, QStringLiteral("INSERT INTO rounds (dataset_id, strategy, budget, model_version_id, created_at) VALUES (?, ?, ?, ?, ?)"),
                                   {dataset, r.strategy, r.budget, r.modelVersion ? QVariant(r.modelVersion) : QVariant(QMetaType(QMetaType::LongLong)), now()},
                                   m_path);
        for (size_t k = 0; k < ids.size(); ++k)
            run(db, QStringLiteral("INSERT INTO round_entries (round_id, rank, trajectory_id, uncertainty) VALUES (?, ?, ?, ?)"),
                {id, int(k) + 1, ids[k], r.queue[k].second}, m_path);
        return id;
    });
}

std::vector<SelectionRound> LabelStore::rounds(const QString &fingerprint)
{
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT r.id, r.strategy, r.budget, r.model_version_id, r.created_at FROM rounds r "
                                         "JOIN datasets d ON d.id = r.dataset_id WHERE d.fingerprint = ? ORDER BY r.id"),
                      {fingerprint}, m_path);
    std::vector<SelectionRound> out;
    while (q.next()) {
        SelectionRound r{q.value(0).toLongLong(), fingerprint, q.value(1).toString(), q.value(2).toInt(), q.value(3).toLongLong(), {}, parseTime(q.value(4))};
        QSqlQuery e = run(db, QStringLiteral("SELECT t.trajectory_key, e.uncertainty FROM round_entries e JOIN trajectories t ON t.id = e.trajectory_id "
                                             "WHERE e.round_id = ? ORDER BY e.rank"),
                          {r.id}, m_path);
        while (e.next())
            r.queue.emplace_back(e.value(0).toString(), e.value(1).toDouble());
        out.push_back(std::move(r));
    }
    return out;
}

void LabelStore::inWriteTransaction(const QString &trajectory, const std::function<void(QSqlDatabase &)> &work)
{
    writeTransaction(trajectory, [&](QSqlDatabase &db) {
        work(db);
        return 0;
    });
}

std::vector<ReviewItem> LabelStore::reviewQueue(const QString &fingerprint)
{
    return reviewOrder(annotations(fingerprint));
}

std::vector<Annotation> LabelStore::unsaved() const
{
    std::lock_guard lock(m_mutex);
    return m_unsaved;
}

void LabelStore::saveUnsavedTo(LabelStore &other)
{
    const std::vector<Annotation> pending = unsaved();
    std::set<QString> registered;
    for (const Annotation &a : pending) {
        if (registered.insert(a.dataset).second) {
            // Carry the policy over too: the rescue database should describe the dataset fully.
            QSqlDatabase db = connection();
            QSqlQuery policy = run(db, QStringLiteral("SELECT policy FROM datasets WHERE fingerprint = ?"), {a.dataset}, m_path);
            other.registerDataset(a.dataset, datasetPath(a.dataset), policy.next() ? policy.value(0).toString() : QString(),
                                  trajectories(a.dataset));
        }
        other.save(a);
    }
    std::lock_guard lock(m_mutex);
    m_unsaved.erase(m_unsaved.begin(), m_unsaved.begin() + long(std::min(pending.size(), m_unsaved.size())));
}

qint64 LabelStore::trajectoryEventId(const QString &fingerprint, const QString &trajectory)
{
    const qint64 tid = trajectoryId(fingerprint, trajectory);
    QSqlDatabase db = connection();
    QSqlQuery q = run(db, QStringLiteral("SELECT MAX(id) FROM events WHERE trajectory_id = ?"), {tid}, m_path, trajectory);
    return q.next() ? q.value(0).toLongLong() : 0;
}

Annotation LabelStore::saveIfUnchanged(const Annotation &a, qint64 basedOnEventId)
{
    TrajectoryRecord record;
    const qint64 tid = trajectoryId(a.dataset, a.trajectory, &record);
    validate(a, record);
    return writeTransaction(a.trajectory, [&](QSqlDatabase &db) {
        // Checked inside the write transaction: no other writer can slip in between (SQLite's
        // write transaction is exclusive; PostgreSQL locks the trajectory's row).
        if (m_backend.kind() == StoreBackend::Postgres)
            run(db, QStringLiteral("SELECT id FROM trajectories WHERE id = ? FOR UPDATE"), {tid}, m_path, a.trajectory);
        QSqlQuery q = run(db, QStringLiteral("SELECT MAX(id) FROM events WHERE trajectory_id = ?"), {tid}, m_path, a.trajectory);
        const qint64 newest = q.next() ? q.value(0).toLongLong() : 0;
        if (newest != basedOnEventId)
            throw StoreError(StoreError::Conflict, m_path, a.trajectory, QStringLiteral("events"),
                             QStringLiteral("changed since the edit began (newest event %1, the edit was based on %2)")
                                 .arg(newest)
                                 .arg(basedOnEventId));
        const Annotation stored = writeOne(db, tid, a, false);
        StoreBackend::notifyChanged(db, a.dataset, m_path);
        return stored;
    });
}

} // namespace failurespot
