#include "annotationcodec.h"

#include "storeerror.h"

namespace failurespot {

namespace {

QJsonValue optionalInt(int v)
{
    return v < 0 ? QJsonValue() : QJsonValue(v);
}

QJsonValue optionalText(const QString &s)
{
    return s.isEmpty() ? QJsonValue() : QJsonValue(s);
}

} // namespace

QJsonObject annotationToJson(const Annotation &a)
{
    return QJsonObject{
        {QStringLiteral("dataset"), a.dataset},
        {QStringLiteral("trajectory"), a.trajectory},
        {QStringLiteral("outcome"), a.outcome ? QJsonValue(outcomeName(*a.outcome)) : QJsonValue()},
        {QStringLiteral("status"), statusName(a.status)},
        {QStringLiteral("t_dev"), optionalInt(a.tDev)},
        {QStringLiteral("t_rec"), optionalInt(a.tRec)},
        {QStringLiteral("annotator"), a.annotator},
        {QStringLiteral("note"), a.note},
        {QStringLiteral("failure_mode"), optionalText(a.failureMode)},
        {QStringLiteral("seconds_spent"), a.secondsSpent},
        {QStringLiteral("timesteps_watched"), a.timestepsWatched},
        {QStringLiteral("source"), sourceName(a.source)},
        {QStringLiteral("created"), a.created.isValid() ? QJsonValue(a.created.toString(Qt::ISODateWithMs)) : QJsonValue()},
        {QStringLiteral("updated"), a.updated.isValid() ? QJsonValue(a.updated.toString(Qt::ISODateWithMs)) : QJsonValue()},
    };
}

Annotation annotationFromJson(const QJsonObject &o, const QString &origin)
{
    Annotation a;
    const QString trajectory = o.value(QStringLiteral("trajectory")).toString();
    auto bad = [&](const char *field, const QString &message) {
        return StoreError(StoreError::Validation, origin, trajectory, QLatin1String(field), message);
    };
    if (trajectory.isEmpty())
        throw bad("trajectory", QStringLiteral("missing"));
    a.trajectory = trajectory;
    a.dataset = o.value(QStringLiteral("dataset")).toString();
    const QJsonValue outcome = o.value(QStringLiteral("outcome"));
    if (!outcome.isNull() && !outcome.isUndefined()) {
        a.outcome = parseOutcome(outcome.toString());
        if (!a.outcome)
            throw bad("outcome", QStringLiteral("'%1' is not one of: clean success, recovered, failure").arg(outcome.toString()));
    }
    const auto status = parseStatus(o.value(QStringLiteral("status")).toString(QStringLiteral("labeled")));
    if (!status)
        throw bad("status", QStringLiteral("'%1' is not a status").arg(o.value(QStringLiteral("status")).toString()));
    a.status = *status;
    for (const char *field : {"t_dev", "t_rec"}) {
        const QJsonValue v = o.value(QLatin1String(field));
        int value = -1;
        if (!v.isNull() && !v.isUndefined()) {
            if (!v.isDouble() || v.toDouble() != double(v.toInt()) || v.toInt() < 0)
                throw bad(field, QStringLiteral("expected a timestamp index >= 0 or null"));
            value = v.toInt();
        }
        (QLatin1String(field) == QLatin1String("t_dev") ? a.tDev : a.tRec) = value;
    }
    a.annotator = o.value(QStringLiteral("annotator")).toString();
    a.note = o.value(QStringLiteral("note")).toString();
    a.failureMode = o.value(QStringLiteral("failure_mode")).toString();
    a.secondsSpent = o.value(QStringLiteral("seconds_spent")).toDouble();
    // Absent in events and files written before version 5: 0, "not measured".
    const QJsonValue watched = o.value(QStringLiteral("timesteps_watched"));
    if (!watched.isNull() && !watched.isUndefined()) {
        if (!watched.isDouble() || watched.toDouble() != double(watched.toInt()) || watched.toInt() < 0)
            throw bad("timesteps_watched", QStringLiteral("expected a whole number of timesteps >= 0"));
        a.timestepsWatched = watched.toInt();
    }
    const auto source = parseSource(o.value(QStringLiteral("source")).toString(QStringLiteral("imported")));
    if (!source)
        throw bad("source", QStringLiteral("'%1' is not a source").arg(o.value(QStringLiteral("source")).toString()));
    a.source = *source;
    a.created = QDateTime::fromString(o.value(QStringLiteral("created")).toString(), Qt::ISODateWithMs);
    a.updated = QDateTime::fromString(o.value(QStringLiteral("updated")).toString(), Qt::ISODateWithMs);
    return a;
}

} // namespace failurespot
