#pragma once

#include "store/annotation.h"

// A label as the store suites write them by hand: who said what about which trajectory, with
// no deviation or recovery marked unless given.
inline failurespot::Annotation storeTestLabel(const QString &dataset, const QString &trajectory, const QString &annotator,
                                              failurespot::Outcome outcome, int tDev = -1, int tRec = -1,
                                              failurespot::AnnotationStatus status = failurespot::AnnotationStatus::Labeled)
{
    failurespot::Annotation a;
    a.dataset = dataset;
    a.trajectory = trajectory;
    a.annotator = annotator;
    a.outcome = outcome;
    a.status = status;
    a.tDev = tDev;
    a.tRec = tRec;
    return a;
}

// The labeled failure the reliability test and its worker process write: every save differs
// only in t_dev, so each acknowledged value can be checked afterwards.
inline failurespot::Annotation failureLabel(const QString &dataset, const QString &trajectory, const QString &annotator, int tDev)
{
    return storeTestLabel(dataset, trajectory, annotator, failurespot::Outcome::Failure, tDev);
}
