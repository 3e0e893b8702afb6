#include "labelimport.h"

#include "annotationcodec.h"
#include "annotationvalidation.h"
#include "datasetregistration.h"
#include "labelcsv.h"
#include "moderesolver.h"
#include "sqlitesupport.h"
#include "storeerror.h"

#include "data/dataerror.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <map>

namespace failurespot {

namespace {

ImportProblem problemFrom(int row, const StoreError &e, const QString &database)
{
    // StoreError's text repeats the database, trajectory and field; the row report lists those
    // separately, so keep only the message.
    QString message = e.text();
    const QString prefix = DataError::format(database, e.trajectory(), e.field(), QString());
    if (message.startsWith(prefix))
        message = message.mid(prefix.size());
    return {row, e.trajectory(), e.field(), message};
}

// The first field in which two labels differ, for the conflict report.
QString differingField(const Annotation &a, const Annotation &b)
{
    if (a.outcome != b.outcome)
        return QStringLiteral("outcome");
    if (a.tDev != b.tDev)
        return QStringLiteral("t_dev");
    if (a.tRec != b.tRec)
        return QStringLiteral("t_rec");
    if (a.status != b.status)
        return QStringLiteral("status");
    if (a.failureMode != b.failureMode)
        return QStringLiteral("failure_mode");
    return QStringLiteral("note");
}

QString describe(const Annotation &a)
{
    auto index = [](int v) { return v < 0 ? QStringLiteral("none") : QString::number(v); };
    return QStringLiteral("%1, %2, t_dev %3, t_rec %4")
        .arg(a.outcome ? outcomeName(*a.outcome) : QStringLiteral("no outcome"), statusName(a.status), index(a.tDev), index(a.tRec));
}

void readRow(const QJsonObject &o, int row, const QString &file, std::vector<ImportRow> &rows, std::vector<ImportProblem> &problems)
{
    try {
        Annotation a = annotationFromJson(o, file);
        // The codec reads an unparseable time as "no time"; an import must not silently drop it.
        for (const char *field : {"created", "updated"}) {
            const QString text = o.value(QLatin1String(field)).toString();
            const QDateTime &time = QLatin1String(field) == QLatin1String("created") ? a.created : a.updated;
            if (!text.isEmpty() && !time.isValid())
                throw StoreError(StoreError::Validation, file, a.trajectory, QLatin1String(field),
                                 QStringLiteral("'%1' is not an ISO 8601 time").arg(text));
        }
        const QJsonValue seconds = o.value(QStringLiteral("seconds_spent"));
        if (!seconds.isUndefined() && !seconds.isNull() && (!seconds.isDouble() || seconds.toDouble() < 0))
            throw StoreError(StoreError::Validation, file, a.trajectory, QStringLiteral("seconds_spent"),
                             QStringLiteral("expected a number of seconds >= 0"));
        rows.push_back({row, a, o.value(QStringLiteral("failure_mode_name")).toString()});
    } catch (const StoreError &e) {
        problems.push_back(problemFrom(row, e, file));
    }
}

} // namespace

QString ImportProblem::text() const
{
    QString s = QStringLiteral("row %1").arg(row);
    if (!trajectory.isEmpty())
        s += QStringLiteral(": trajectory '%1'").arg(trajectory);
    if (!field.isEmpty())
        s += QStringLiteral(": field '%1'").arg(field);
    return s + QStringLiteral(": ") + message;
}

LabelFormat labelFormatForFile(const QString &file)
{
    return QFileInfo(file).suffix().compare(QLatin1String("json"), Qt::CaseInsensitive) == 0 ? LabelFormat::Json : LabelFormat::Csv;
}

std::vector<ImportRow> readLabelFile(const QString &file, LabelFormat format, std::vector<ImportProblem> &problems)
{
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly))
        throw StoreError(StoreError::Io, file, QString(), QString(), QStringLiteral("cannot read: %1").arg(in.errorString()));
    const QByteArray bytes = in.readAll();
    std::vector<ImportRow> rows;
    if (format == LabelFormat::Json) {
        QJsonParseError error;
        const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
        if (error.error != QJsonParseError::NoError)
            throw StoreError(StoreError::Validation, file, QString(), QString(),
                             QStringLiteral("not JSON at offset %1: %2").arg(error.offset).arg(error.errorString()));
        const QJsonArray list = document.isArray() ? document.array() : document.object().value(QStringLiteral("annotations")).toArray();
        if (!document.isArray() && !document.object().value(QStringLiteral("annotations")).isArray())
            throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("annotations"),
                             QStringLiteral("expected a list of annotations, or an object with an \"annotations\" list"));
        for (qsizetype k = 0; k < list.size(); ++k) {
            if (!list.at(k).isObject())
                problems.push_back({int(k) + 1, QString(), QString(), QStringLiteral("not a JSON object")});
            else
                readRow(list.at(k).toObject(), int(k) + 1, file, rows, problems);
        }
        return rows;
    }
    if (format != LabelFormat::Csv)
        throw StoreError(StoreError::Validation, file, QString(), QString(), QStringLiteral("only CSV and JSON label files can be imported"));
    const std::vector<QStringList> records = parseCsv(bytes, file);
    if (records.empty() || !records.front().contains(QStringLiteral("trajectory")))
        throw StoreError(StoreError::Validation, file, QString(), QStringLiteral("trajectory"),
                         QStringLiteral("the header row has no 'trajectory' column"));
    const QStringList header = records.front();
    for (size_t r = 1; r < records.size(); ++r) {
        QString badField;
        const QJsonObject o = csvRecordToJson(header, records[r], &badField);
        if (!badField.isEmpty()) {
            const qsizetype column = header.indexOf(QStringLiteral("trajectory"));
            problems.push_back({int(r), column < records[r].size() ? records[r].at(column) : QString(), badField,
                                QStringLiteral("'%1' is not a number").arg(records[r].value(header.indexOf(badField)))});
            continue;
        }
        readRow(o, int(r), file, rows, problems);
    }
    return rows;
}

LabelImportResult importLabels(LabelStore &store, const std::vector<ImportRow> &input, const LabelImportOptions &options,
                               std::vector<ImportProblem> problems)
{
    LabelImportResult result;
    const QStringList registered = store.datasets();
    std::map<QString, std::map<QString, TrajectoryRecord>> trajectories;
    for (const QString &d : registered)
        for (const TrajectoryRecord &t : store.trajectories(d))
            trajectories[d][t.key] = t;
    if (options.rollouts && !options.dataset.isEmpty() && !trajectories.count(options.dataset))
        for (const TrajectoryRecord &t : trajectoryRecords(*options.rollouts))
            trajectories[options.dataset][t.key] = t;

    struct Pending
    {
        Annotation annotation;
        bool replaces = false;
    };
    std::vector<Pending> pending;
    std::map<std::tuple<QString, QString, QString>, int> seen; // (dataset, trajectory, annotator) -> row
    ModeResolver modes(store.taxonomy(), options.modeMap, options.strictModes);
    for (const ImportRow &row : input) {
        Annotation a = row.annotation;
        a.failureMode = modes.resolve(a.failureMode, row.failureModeName);
        auto problem = [&](const QString &field, const QString &message) {
            problems.push_back({row.row, a.trajectory, field, message});
        };
        if (a.dataset.isEmpty())
            a.dataset = options.dataset;
        if (a.annotator.trimmed().isEmpty())
            a.annotator = options.annotator;
        if (a.dataset.isEmpty()) {
            problem(QStringLiteral("dataset"), QStringLiteral("no dataset fingerprint: name it in the row or pass --dataset ROLLOUTS.h5"));
            continue;
        }
        const auto dataset = trajectories.find(a.dataset);
        if (dataset == trajectories.end()) {
            problem(QStringLiteral("dataset"),
                    QStringLiteral("dataset %1 is not registered in %2; pass --dataset ROLLOUTS.h5 to register it").arg(a.dataset, store.path()));
            continue;
        }
        const auto record = dataset->second.find(a.trajectory);
        if (record == dataset->second.end()) {
            problem(QStringLiteral("trajectory"), QStringLiteral("no such trajectory in dataset %1").arg(a.dataset));
            continue;
        }
        try {
            validateAnnotation(a, record->second, modes.taxonomy(), store.path());
        } catch (const StoreError &e) {
            problems.push_back(problemFrom(row.row, e, store.path()));
            continue;
        }
        const auto key = std::make_tuple(a.dataset, a.trajectory, a.annotator);
        if (const auto earlier = seen.find(key); earlier != seen.end()) {
            problem(QStringLiteral("annotator"),
                    QStringLiteral("row %1 already labels this trajectory for annotator '%2'").arg(earlier->second).arg(a.annotator));
            continue;
        }
        seen[key] = row.row;
        const std::optional<Annotation> stored = store.find(a.dataset, a.trajectory, a.annotator);
        if (stored && stored->sameLabel(a)) {
            ++result.unchanged;
            continue;
        }
        if (stored && !options.force) {
            problem(differingField(*stored, a),
                    QStringLiteral("conflicts with the stored label of annotator '%1' (stored: %2; file: %3); --force overwrites it")
                        .arg(a.annotator, describe(*stored), describe(a)));
            continue;
        }
        pending.push_back({a, bool(stored)});
    }
    result.problems = std::move(problems);
    result.newModes = modes.newModes();
    if (!result.ok()) {
        result.unchanged = 0;
        return result;
    }

    if (options.dryRun) {
        for (const Pending &p : pending)
            ++(p.replaces ? result.replaced : result.added);
        return result;
    }
    if (options.rollouts)
        registerRolloutDataset(store, *options.rollouts);
    // One transaction with the file's times kept, so export -> import -> export is identical
    // and an I/O failure midway leaves nothing half-imported.
    std::vector<Annotation> batch;
    for (const Pending &p : pending) {
        batch.push_back(p.annotation);
        ++(p.replaces ? result.replaced : result.added);
    }
    store.saveAll(batch, true, NewModes{modes.newModes(), options.annotator.isEmpty() ? QStringLiteral("import") : options.annotator});
    return result;
}

std::vector<ImportRow> groundTruthRows(const RolloutDataset &dataset, const QString &fingerprint, const QString &annotator,
                                       int *skipped)
{
    std::vector<ImportRow> rows;
    int without = 0;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (!t.hasGroundTruth) {
            ++without;
            continue;
        }
        Annotation a;
        a.dataset = fingerprint;
        a.trajectory = t.key;
        a.annotator = annotator;
        a.status = AnnotationStatus::Labeled;
        a.source = AnnotationSource::Simulated;
        const bool failed = t.hasSuccess && !t.success;
        if (failed) {
            a.outcome = Outcome::Failure;
            a.tDev = t.gtTDev;
        } else if (t.gtTDev >= 0) {
            a.outcome = Outcome::Recovered;
            a.tDev = t.gtTDev;
            a.tRec = t.gtTRec;
        } else {
            a.outcome = Outcome::CleanSuccess;
        }
        if (*a.outcome != Outcome::CleanSuccess && t.gtMode != QLatin1String("none"))
            a.failureMode = t.gtMode;
        rows.push_back({t.index + 1, a, QString()});
    }
    if (skipped)
        *skipped = without;
    return rows;
}

} // namespace failurespot
