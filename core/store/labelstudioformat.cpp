#include "labelstudioformat.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace failurespot {

namespace {

QJsonValue orNull(const QString &s)
{
    return s.isEmpty() ? QJsonValue() : QJsonValue(s);
}

QJsonValue orNull(int v)
{
    return v < 0 ? QJsonValue() : QJsonValue(v);
}

} // namespace

QByteArray labelStudioTasks(const LabelSet &labels)
{
    QJsonArray tasks;
    int taskId = 0;
    for (const QString &dataset : labels.datasets) {
        for (const TrajectoryRecord &t : labels.trajectoriesOf(dataset)) {
            QJsonArray annotations;
            int resultId = 0;
            // The store lists a trajectory's annotations ordered by annotator, so each annotator
            // gets exactly one entry: Label Studio's unit of "one person's work on a task".
            for (const Annotation &a : labels.annotations) {
                if (a.dataset != dataset || a.trajectory != t.key)
                    continue;
                QJsonArray result;
                if (const auto segment = failureSegment(a, t.length)) {
                    const QJsonObject range{{QStringLiteral("start"), segment->first}, {QStringLiteral("end"), segment->second}};
                    result.append(QJsonObject{
                        {QStringLiteral("id"), QStringLiteral("%1-%2").arg(taskId + 1).arg(++resultId)},
                        {QStringLiteral("from_name"), QStringLiteral("failure")},
                        {QStringLiteral("to_name"), QStringLiteral("timeline")},
                        {QStringLiteral("type"), QStringLiteral("timelinelabels")},
                        {QStringLiteral("origin"), QStringLiteral("manual")},
                        {QStringLiteral("value"), QJsonObject{{QStringLiteral("ranges"), QJsonArray{range}},
                                                              {QStringLiteral("timelinelabels"), QJsonArray{outcomeName(*a.outcome)}}}},
                    });
                }
                annotations.append(QJsonObject{
                    {QStringLiteral("result"), result},
                    {QStringLiteral("created_at"), a.created.isValid() ? QJsonValue(a.created.toString(Qt::ISODateWithMs)) : QJsonValue()},
                    {QStringLiteral("updated_at"), a.updated.isValid() ? QJsonValue(a.updated.toString(Qt::ISODateWithMs)) : QJsonValue()},
                    {QStringLiteral("lead_time"), a.secondsSpent},
                    {QStringLiteral("meta"), QJsonObject{
                        {QStringLiteral("annotator"), a.annotator},
                        {QStringLiteral("outcome"), a.outcome ? QJsonValue(outcomeName(*a.outcome)) : QJsonValue()},
                        {QStringLiteral("status"), statusName(a.status)},
                        {QStringLiteral("t_dev"), orNull(a.tDev)},
                        {QStringLiteral("t_rec"), orNull(a.tRec)},
                        {QStringLiteral("failure_mode"), orNull(a.failureMode)},
                        {QStringLiteral("failure_mode_name"), a.failureMode.isEmpty() ? QJsonValue() : QJsonValue(labels.taxonomy.displayName(a.failureMode))},
                        {QStringLiteral("note"), a.note},
                        {QStringLiteral("source"), sourceName(a.source)},
                        // lead_time is Label Studio's seconds; it has no field for how much was watched.
                        {QStringLiteral("timesteps_watched"), a.timestepsWatched},
                    }},
                });
            }
            tasks.append(QJsonObject{
                {QStringLiteral("id"), ++taskId},
                {QStringLiteral("data"), QJsonObject{
                    {QStringLiteral("trajectory"), t.key},
                    {QStringLiteral("dataset"), dataset},
                    {QStringLiteral("task"), t.task},
                    {QStringLiteral("length"), t.length},
                    {QStringLiteral("success"), t.success ? QJsonValue(*t.success) : QJsonValue()},
                }},
                {QStringLiteral("annotations"), annotations},
            });
        }
    }
    return QJsonDocument(tasks).toJson(QJsonDocument::Indented);
}

} // namespace failurespot
