#include "labelstorerows.h"

#include "labelstore.h"
#include "sqlitesupport.h"

#include <QJsonDocument>

namespace failurespot::storerows {

using namespace sql;

const QString &annotationColumns()
{
    static const QString columns = QStringLiteral(
        "a.id, t.trajectory_key, a.outcome, a.t_dev, a.t_rec, a.status, a.annotator, a.note, a.failure_mode, "
        "a.seconds_spent, a.source, a.created_at, a.updated_at, d.fingerprint, a.timesteps_watched");
    return columns;
}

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
    a.timestepsWatched = q.value(14).toInt();
    return a;
}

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

QString nonNull(const QString &s)
{
    return s.isNull() ? QStringLiteral("") : s;
}

} // namespace failurespot::storerows
