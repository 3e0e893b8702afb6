#pragma once

#include "trajectorycurves.h"

#include "active/roundmodel.h"
#include "store/annotation.h"
#include "data/timeaxis.h"
#include "modesdialog.h"
#include "store/failuretaxonomy.h"

#include <QObject>
#include <QStringList>

#include <memory>
#include <optional>

namespace failurespot {

class AnnotationController;
class FeatureOverviewLoader;
class FramePrefetcher;
class LabelChangeNotifier;
class PendingEdits;
class PlaybackController;
class QueueModel;
class RetrainingController;
class WorkbenchSession;
struct RoundModel;

// The active-learning loop behind the window: opens a project, follows the current trajectory
// (its time axis, frames, curves and label), retrains in the background after every N new
// labels or on demand, and re-ranks the queue when a model arrives. Panels only talk to it
// through signals and these methods.
class WorkbenchController : public QObject
{
    Q_OBJECT

public:
    explicit WorkbenchController(QObject *parent = nullptr);
    ~WorkbenchController() override;

    // Writes one taxonomy edit by this annotator (an event in the database) and re-reads the
    // taxonomy (taxonomyChanged). Returns the store's error text, empty on success.
    QString changeMode(const ModeChange &change);
    FailureTaxonomy taxonomy() const;

    // Opens a rollout file or folder and its label database; false (with errorOccurred) when
    // either cannot be opened; the previous project then stays open.
    bool open(const QString &path, const QString &databasePath = {});
    bool isOpen() const { return bool(m_session); }
    WorkbenchSession *session() const { return m_session.get(); }

    PlaybackController *playback() const { return m_playback; }
    FramePrefetcher *frames() const { return m_frames; }
    // Principal components for the features view, fitted in the background once the view asks
    // for the open dataset's (a file with video may never need them).
    FeatureOverviewLoader *featureOverviews() const { return m_featureOverviews; }
    QueueModel *queueModel() const { return m_queue; }
    AnnotationController *annotation() const { return m_annotation.get(); }
    // Changes refused during an outage, waiting to be re-saved (null before a project opens).
    PendingEdits *pendingEdits() const { return m_pending.get(); }
    RetrainingController *retraining() const { return m_retraining; }

    int currentTrajectory() const { return m_current; }
    const TimeAxis &timeAxis() const { return m_axis; }
    int currentTimestamp() const;
    // Discovery's failure mode for a failed trajectory under the current model ("" = none).
    QString suggestedMode(int index) const;
    const TrajectoryCurves &currentCurves() const { return m_curves; }
    // "version 3: fine-tuning on 12 labels" for the current model ("" with no project open).
    QString modelDescription() const;

    void setCurrentTrajectory(int index);
    void seekTimestamp(int t);
    // The timestamp a mark made now refers to: the current one, or, with the delayed-mark
    // option during playback, the one shown the reaction time earlier.
    int markTimestamp() const;
    void markDev();
    void markRec();

    // The next trajectory to label after the current one in `rankedKeys` (the queue's order):
    // not finished by this annotator and not leased to someone else; -1 when none.
    int nextToLabel(const QStringList &rankedKeys);
    // Review mode: the queue ranks "needs review" flags and disagreements between annotators
    // first (the reviewer's order from the store), and showing one lists every annotator's label.
    void setReviewMode(bool on);
    void retrainNow();
    void cancelTraining();
    // Settings that change what the loop does (read from WorkbenchSettings).
    void reloadSettings();
    // Labels are saved under this name instead of the settings' annotator (for this run only).
    void setAnnotatorOverride(const QString &name) { m_annotatorOverride = name; }
    // What the user should know about the detector of this project (ModelPanel::setNotices):
    // the representation when the file has no policy features, a saved version whose files
    // are not on this machine, why no detector can be trained.
    const QStringList &notices() const { return m_notices; }
    // True when training failed before any model existed: the window says why instead of
    // waiting for a model that will not come.
    bool trainingUnavailable() const { return !m_unavailableReason.isEmpty(); }
    const QString &unavailableReason() const { return m_unavailableReason; }

Q_SIGNALS:
    void opened(const QString &path);
    void errorOccurred(const QString &title, const QString &text);
    void statusMessage(const QString &text);
    void trajectoryShown(int index);
    void curvesChanged(const failurespot::TrajectoryCurves &curves);
    void playheadMoved(double timestamp);
    void modelAdopted();
    void budgetChanged(int labeled, int budget);
    void trainingStarted(const QString &what);
    void trainingProgress(failurespot::TrainingPhase phase, int epoch, int epochs, double validation);
    void trainingEnded(const QString &outcome);
    void noticesChanged(const QStringList &notices);
    // No model exists and training failed: `reason` says why in the user's terms.
    void trainingUnavailableChanged(const QString &reason);
    // An edit made during an outage met a newer change when re-saved: the annotator decides.
    void editConflicted(int index, const failurespot::Annotation &mine, const QString &theirs);
    // The database's failure-mode taxonomy, at open and whenever a client changes it.
    void taxonomyChanged(const failurespot::FailureTaxonomy &taxonomy);

private:
    // With a saved model's request, re-scores it; otherwise trains from the labels so far.
    void startTraining(std::optional<RoundRequest> saved = std::nullopt);
    void adopt(std::shared_ptr<const RoundModel> model, bool scoreOnly);
    void refreshQueue();
    // The session's curves with the score's legend named.
    TrajectoryCurves curvesOf(int index) const;
    void watchOtherAnnotators();
    void refreshTaxonomy();
    void labelFinished();
    void trainingFailed(const QString &message);
    void setNotices(QStringList notices);

    std::unique_ptr<WorkbenchSession> m_session;
    std::unique_ptr<AnnotationController> m_annotation;
    std::unique_ptr<PendingEdits> m_pending; // after m_annotation: destroyed before it
    std::unique_ptr<LabelChangeNotifier> m_notifier; // other annotators' saves
    PlaybackController *m_playback;
    FramePrefetcher *m_frames;
    FeatureOverviewLoader *m_featureOverviews;
    QueueModel *m_queue;
    RetrainingController *m_retraining;
    int m_current = -1;
    TimeAxis m_axis;
    TrajectoryCurves m_curves;
    int m_labelsSinceTraining = 0;
    bool m_autoRetrain = true;
    int m_retrainEvery = 5;
    bool m_delayedMark = false;
    int m_reactionMs = 300;
    QString m_annotatorOverride;
    QStringList m_notices;
    QString m_unavailableReason;
};

} // namespace failurespot
