#pragma once

#include "store/annotation.h"

// The labeled failure the reliability test and its worker process write: every save differs
// only in t_dev, so each acknowledged value can be checked afterwards.
inline failurespot::Annotation failureLabel(const QString &dataset, const QString &trajectory, const QString &annotator, int tDev)
{
    failurespot::Annotation a;
    a.dataset = dataset;
    a.trajectory = trajectory;
    a.annotator = annotator;
    a.outcome = failurespot::Outcome::Failure;
    a.status = failurespot::AnnotationStatus::Labeled;
    a.tDev = tDev;
    return a;
}
