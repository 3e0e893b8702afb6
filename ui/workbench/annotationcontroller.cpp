#include "annotationcontroller.h"

#include "pendingedits.h"
#include "workbenchsession.h"

#include "data/rolloutdataset.h"
#include "store/storeerror.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

AnnotationController::AnnotationController(WorkbenchSession *session, QObject *parent)
    : QObject(parent), m_session(session)
{
}

bool AnnotationController::isComplete(const Annotation &a)
{
    if (!a.outcome)
        return false;
    switch (*a.outcome) {
    case Outcome::CleanSuccess: return true;
    case Outcome::Failure: return a.tDev >= 0;
    case Outcome::Recovered: return a.tDev >= 0 && a.tRec > a.tDev;
    }
    return false;
}

void AnnotationController::setTrajectory(int index, int suggestion)
{
    m_index = index;
    m_suggestion = suggestion;
    m_clock.restart();
    // A new visit counts from nothing; the playhead's next move (the first frame shown) counts.
    m_watched.assign(index >= 0 ? size_t(std::max(0, m_session->dataset()->trajectory(index).numTimestamps)) : 0, 0);
    m_watchedCount = 0;
    reload();
}

void AnnotationController::notePlayhead(double position)
{
    if (m_index < 0 || !std::isfinite(position) || position < 0.0)
        return;
    const double timestep = std::floor(position);
    if (timestep >= double(m_watched.size()))
        return;
    char &seen = m_watched[size_t(timestep)];
    if (!seen) {
        seen = 1;
        ++m_watchedCount;
    }
}

int AnnotationController::timestepsWatched() const
{
    return std::max(m_draft.timestepsWatched, m_watchedCount);
}

void AnnotationController::setSuggestion(int suggestion)
{
    m_suggestion = suggestion;
    Q_EMIT annotationShown(m_draft);
}

void AnnotationController::reload()
{
    m_draft = Annotation();
    if (m_index >= 0) {
        if (const std::optional<Annotation> stored = m_session->annotation(m_index))
            m_draft = *stored;
        m_draft.trajectory = m_session->dataset()->trajectory(m_index).key;
        try {
            m_baseEvent = m_session->trajectoryEventId(m_index);
        } catch (const StoreError &) {
            m_baseEvent = -1; // unknown (database unreachable): a re-save then always asks
        }
        // An edit still waiting to be saved is what the annotator last saw: show it.
        if (const std::optional<Annotation> waiting = m_pending ? m_pending->pending(m_index) : std::nullopt)
            m_draft = *waiting;
    }
    Q_EMIT annotationShown(m_draft);
}

void AnnotationController::setPendingEdits(PendingEdits *pending)
{
    m_pending = pending;
    connect(pending, &PendingEdits::saved, this, [this](int index, const Annotation &) {
        if (index == m_index)
            reload();
        Q_EMIT message(tr("Saved the change to %1 made while the database was unreachable.")
                           .arg(m_session->dataset()->trajectory(index).key));
    });
    connect(pending, &PendingEdits::discarded, this, [this](int index) {
        if (index == m_index)
            reload();
        Q_EMIT message(tr("Kept the newer label of %1; your change made during the outage was dropped.")
                           .arg(m_session->dataset()->trajectory(index).key));
    });
}

bool AnnotationController::keepForLater(const Annotation &next, const QString &reason)
{
    if (!m_pending)
        return false;
    const bool first = m_pending->count() == 0;
    m_pending->keep(m_index, next, m_baseEvent);
    m_draft = next;
    // One dialog per outage, not one per key press; the status bar says it every time.
    const QString text = tr("The change to %1 is not saved yet: the database cannot be written (%2). It is kept and "
                            "saved automatically as soon as the database is back; if someone changes this trajectory "
                            "meanwhile, you will be asked which version stays.")
                             .arg(next.trajectory, reason);
    if (first)
        Q_EMIT storeFailed(text);
    else
        Q_EMIT message(text);
    return true;
}

double AnnotationController::secondsSpent() const
{
    // Nanoseconds: whole milliseconds would drop the time between saves that follow each other
    // in under a millisecond, and those add up over a session.
    return m_draft.secondsSpent + (m_clock.isValid() ? double(m_clock.nsecsElapsed()) / 1e9 : 0.0);
}

bool AnnotationController::commit(Annotation next)
{
    if (m_index < 0)
        return false;
    const bool explicitStatus = next.status == AnnotationStatus::Skipped || next.status == AnnotationStatus::Unclear ||
                                (next.status == AnnotationStatus::NeedsReview && isComplete(next));
    if (!explicitStatus)
        next.status = isComplete(next) ? AnnotationStatus::Labeled : AnnotationStatus::Unlabeled;
    next.secondsSpent = secondsSpent();
    next.timestepsWatched = timestepsWatched();
    next.source = AnnotationSource::Human;
    const bool wasLabeled = m_draft.status == AnnotationStatus::Labeled;
    try {
        if (m_pending && m_pending->pending(m_index)) // an older edit still waits: this one joins it
            throw StoreError(StoreError::Busy, QString(), next.trajectory, QString(), tr("an earlier change is still waiting"));
        m_draft = m_session->save(next);
        m_clock.restart();
        try {
            m_baseEvent = m_session->trajectoryEventId(m_index);
        } catch (const StoreError &) {
            m_baseEvent = -1;
        }
    } catch (const StoreError &e) {
        if (e.kind() == StoreError::Validation)
            Q_EMIT error(e.text());
        else if (e.kind() != StoreError::Conflict && e.kind() != StoreError::NotFound && keepForLater(next, e.text())) {
            m_clock.restart();
            Q_EMIT annotationShown(m_draft);
            return false;
        } else
            Q_EMIT storeFailed(tr("The change to %1 was not saved, and the label shown is the one still in the "
                                  "database. Repeat the change once the database is writable again.\n\n%2")
                                   .arg(next.trajectory, e.text()));
        Q_EMIT annotationShown(m_draft);
        return false;
    }
    Q_EMIT annotationShown(m_draft);
    if (!wasLabeled && m_draft.status == AnnotationStatus::Labeled)
        Q_EMIT labelFinished(m_index);
    return true;
}

void AnnotationController::setOutcome(Outcome outcome)
{
    Annotation next = m_draft;
    next.outcome = outcome;
    if (outcome == Outcome::CleanSuccess) {
        next.tDev = next.tRec = -1;
        next.failureMode.clear();
    } else if (outcome == Outcome::Failure) {
        next.tRec = -1;
    }
    if (next.status == AnnotationStatus::Skipped || next.status == AnnotationStatus::Unclear)
        next.status = AnnotationStatus::Unlabeled; // choosing an outcome resumes labeling
    commit(next);
}

void AnnotationController::markDev(int timestamp)
{
    if (m_index < 0)
        return;
    Annotation next = m_draft;
    next.tDev = timestamp;
    // An onset implies a deviation: a recorded success recovered from it, anything else failed.
    if (!next.outcome || *next.outcome == Outcome::CleanSuccess) {
        const TrajectoryInfo &t = m_session->dataset()->trajectory(m_index);
        next.outcome = t.hasSuccess && t.success ? Outcome::Recovered : Outcome::Failure;
    }
    if (next.tRec >= 0 && next.tRec <= timestamp)
        next.tRec = -1;
    commit(next);
}

void AnnotationController::markRec(int timestamp)
{
    if (m_index < 0)
        return;
    if (m_draft.tDev < 0) {
        Q_EMIT error(tr("Mark the failure onset (D) before the recovery."));
        return;
    }
    Annotation next = m_draft;
    next.outcome = Outcome::Recovered;
    next.tRec = timestamp;
    commit(next);
}

void AnnotationController::acceptSuggestion()
{
    if (m_suggestion < 0) {
        Q_EMIT message(tr("The detector raised no alarm on this trajectory: nothing to accept."));
        return;
    }
    markDev(m_suggestion);
}

void AnnotationController::clearMarks()
{
    Annotation next = m_draft;
    next.tDev = next.tRec = -1;
    commit(next);
}

void AnnotationController::toggleSkip()
{
    Annotation next = m_draft;
    next.status = next.status == AnnotationStatus::Skipped ? AnnotationStatus::Unlabeled : AnnotationStatus::Skipped;
    commit(next);
}

void AnnotationController::toggleUnclear()
{
    Annotation next = m_draft;
    next.status = next.status == AnnotationStatus::Unclear ? AnnotationStatus::Unlabeled : AnnotationStatus::Unclear;
    commit(next);
}

void AnnotationController::toggleNeedsReview()
{
    // A flag on a finished label: it stays in the training set, and reviewers see it first.
    Annotation next = m_draft;
    if (next.status == AnnotationStatus::NeedsReview) {
        next.status = isComplete(next) ? AnnotationStatus::Labeled : AnnotationStatus::Unlabeled;
    } else if (isComplete(next)) {
        next.status = AnnotationStatus::NeedsReview;
    } else {
        Q_EMIT error(tr("Finish the label first; a flag asks a reviewer to check a finished label."));
        return;
    }
    commit(next);
}

void AnnotationController::setNote(const QString &note)
{
    if (m_index < 0 || note == m_draft.note)
        return;
    Annotation next = m_draft;
    next.note = note;
    commit(next);
}

void AnnotationController::setFailureMode(const QString &mode)
{
    if (m_index < 0 || mode == m_draft.failureMode)
        return;
    Annotation next = m_draft;
    next.failureMode = mode;
    commit(next);
}

void AnnotationController::setTaxonomy(const FailureTaxonomy &taxonomy)
{
    m_taxonomy = taxonomy;
    // A suggestion for a mode retired meanwhile is no longer offered.
    if (!m_modeSuggestion.isEmpty() && !m_taxonomy.activeIds().contains(m_modeSuggestion))
        m_modeSuggestion.clear();
    if (m_index >= 0)
        Q_EMIT annotationShown(m_draft);
}

void AnnotationController::nextFailureMode()
{
    setFailureMode(m_taxonomy.nextActive(m_draft.failureMode));
}

void AnnotationController::setModeSuggestion(const QString &mode)
{
    // The discovery names clusters with the built-in ids; a database that retired or never
    // had that mode gets no suggestion.
    m_modeSuggestion = m_taxonomy.activeIds().contains(mode) ? mode : QString();
    Q_EMIT annotationShown(m_draft);
}

void AnnotationController::acceptModeSuggestion()
{
    if (m_modeSuggestion.isEmpty()) {
        Q_EMIT message(tr("No failure mode is suggested for this trajectory."));
        return;
    }
    setFailureMode(m_modeSuggestion);
}

bool AnnotationController::finish()
{
    if (m_index < 0)
        return false;
    // Nothing to write: every change was saved when it was made (with the time spent so far),
    // and a time-only save would put an empty step into the undo history.
    if (m_draft.status == AnnotationStatus::Skipped || m_draft.status == AnnotationStatus::Unclear || isComplete(m_draft))
        return true;
    if (!m_draft.outcome)
        Q_EMIT error(tr("Choose the outcome first: 1 clean success, 2 recovered, 3 failure (or S to skip)."));
    else if (m_draft.tDev < 0)
        Q_EMIT error(tr("Mark the failure onset with D (or accept the detector's with A)."));
    else
        Q_EMIT error(tr("Mark the recovery with R, after the onset."));
    return false;
}

void AnnotationController::refreshFromStore(int index)
{
    if (index == m_index) {
        reload();
    } else {
        Q_EMIT trajectoryRequested(index);
    }
}

void AnnotationController::undo()
{
    try {
        if (const std::optional<int> index = m_session->undo()) {
            refreshFromStore(*index);
            Q_EMIT message(tr("Undone (%1).").arg(m_session->dataset()->trajectory(*index).key));
        } else {
            Q_EMIT message(tr("Nothing to undo."));
        }
    } catch (const StoreError &e) {
        Q_EMIT storeFailed(e.text());
    }
}

void AnnotationController::redo()
{
    try {
        if (const std::optional<int> index = m_session->redo()) {
            refreshFromStore(*index);
            Q_EMIT message(tr("Redone (%1).").arg(m_session->dataset()->trajectory(*index).key));
        } else {
            Q_EMIT message(tr("Nothing to redo."));
        }
    } catch (const StoreError &e) {
        Q_EMIT storeFailed(e.text());
    }
}

} // namespace failurespot
