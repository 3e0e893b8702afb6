#pragma once

#include "store/annotation.h"
#include "store/failuretaxonomy.h"

#include <QElapsedTimer>
#include <QObject>

#include <optional>
#include <vector>

namespace failurespot {

class PendingEdits;
class WorkbenchSession;

// Edits one trajectory's annotation at a time and writes every change to the store at once.
// The status follows the content: complete labels (a clean success; a failure with t_dev; a
// recovered success with t_dev < t_rec) are "labeled", incomplete ones stay "unlabeled" until
// finished, skip and unclear are explicit. A change the store refuses leaves the previous
// state in place and reports why.
class AnnotationController : public QObject
{
    Q_OBJECT

public:
    explicit AnnotationController(WorkbenchSession *session, QObject *parent = nullptr);

    // -1 = none. `suggestion` is the detector's onset tau_alpha (-1 = none).
    void setTrajectory(int index, int suggestion);
    void setSuggestion(int suggestion);
    int trajectory() const { return m_index; }
    const Annotation &current() const { return m_draft; }
    int suggestion() const { return m_suggestion; }
    double secondsSpent() const;
    // The playhead moved (WorkbenchController::playheadMoved: in timesteps, fractional between
    // two policy queries of a video): the timestep on screen, its integer part, counts as
    // watched. A video frame and, without video, the score chart's cursor both arrive here.
    void notePlayhead(double position);
    // Distinct timesteps on screen since the trajectory was shown, or the count stored from an
    // earlier visit when that is larger (its set is not stored, so the union is unknown and the
    // larger count is its best lower bound). Saved with every change, like secondsSpent.
    int timestepsWatched() const;

    void setOutcome(Outcome outcome);
    void markDev(int timestamp);
    void markRec(int timestamp);
    void acceptSuggestion();
    void clearMarks();
    void toggleSkip();
    void toggleUnclear();
    void toggleNeedsReview();
    void setNote(const QString &note);
    // The failure mode ("" = none): cycles none -> each active mode of the database's
    // taxonomy -> none; the suggestion comes from the clustering of failed trajectories
    // (empty = none) and is only offered when that mode is active.
    void setTaxonomy(const FailureTaxonomy &taxonomy);
    const FailureTaxonomy &taxonomy() const { return m_taxonomy; }
    void setFailureMode(const QString &mode);
    void nextFailureMode();
    void setModeSuggestion(const QString &mode);
    const QString &modeSuggestion() const { return m_modeSuggestion; }
    void acceptModeSuggestion();
    // True when the annotation is complete (the caller then moves on); otherwise reports why not.
    bool finish();
    void undo();
    void redo();

    static bool isComplete(const Annotation &a);
    // Where changes the database refused for a passing reason wait to be re-saved (null: none
    // are kept, the change is lost and the annotator is told to repeat it).
    void setPendingEdits(PendingEdits *pending);

Q_SIGNALS:
    void annotationShown(const failurespot::Annotation &annotation);
    void labelFinished(int index);         // the trajectory just became "labeled"
    void trajectoryRequested(int index);   // undo/redo changed another trajectory: show it
    void message(const QString &text);     // one line for the status bar
    void error(const QString &text);       // a change the rules refuse (status bar)
    void storeFailed(const QString &text); // the database could not be written (dialog)

private:
    bool commit(Annotation next);
    void reload();
    void refreshFromStore(int index);
    bool keepForLater(const Annotation &next, const QString &reason);

    WorkbenchSession *m_session;
    int m_index = -1;
    int m_suggestion = -1;
    QString m_modeSuggestion;
    FailureTaxonomy m_taxonomy = FailureTaxonomy::builtIn();
    Annotation m_draft;
    QElapsedTimer m_clock; // time on the current trajectory since the last save
    std::vector<char> m_watched; // per timestep of the current trajectory: on screen since it was shown
    int m_watchedCount = 0;
    PendingEdits *m_pending = nullptr;
    qint64 m_baseEvent = 0; // the trajectory's newest event when the shown state was read
};

} // namespace failurespot
