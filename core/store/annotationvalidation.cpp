#include "annotationvalidation.h"

#include "storeerror.h"

namespace failurespot {

void validateAnnotation(const Annotation &a, const TrajectoryRecord &t, const FailureTaxonomy &taxonomy, const QString &database)
{
    auto bad = [&](const char *field, const QString &message) {
        throw StoreError(StoreError::Validation, database, a.trajectory, QLatin1String(field), message);
    };
    if (a.annotator.trimmed().isEmpty())
        bad("annotator", QStringLiteral("every annotation needs an annotator"));
    if (a.status == AnnotationStatus::Labeled && !a.outcome)
        bad("outcome", QStringLiteral("a labeled trajectory needs an outcome (clean success, recovered or failure)"));
    if (a.tDev >= t.length || a.tDev < -1)
        bad("t_dev", QStringLiteral("%1 is outside [0, T = %2)").arg(a.tDev).arg(t.length));
    if (a.tRec >= t.length || a.tRec < -1)
        bad("t_rec", QStringLiteral("%1 is outside [0, T = %2)").arg(a.tRec).arg(t.length));
    // Distinct timesteps of this trajectory: never more than it has.
    if (a.timestepsWatched < 0 || a.timestepsWatched > t.length)
        bad("timesteps_watched", QStringLiteral("%1 is outside [0, T = %2]").arg(a.timestepsWatched).arg(t.length));
    if (a.tRec >= 0 && a.outcome != Outcome::Recovered)
        bad("t_rec", QStringLiteral("only a recovered success has a recovery time"));
    // Retired modes stay valid: the labels that carry them were right when they were made.
    if (!a.failureMode.isEmpty() && !taxonomy.find(a.failureMode))
        bad("failure_mode", QStringLiteral("'%1' is not one of: %2").arg(a.failureMode, taxonomy.ids().join(QStringLiteral(", "))));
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

} // namespace failurespot
