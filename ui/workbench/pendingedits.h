#pragma once

#include "store/annotation.h"

#include <QObject>
#include <QTimer>

#include <map>

namespace failurespot {

class WorkbenchSession;

// Label changes the database refused for a passing reason (a server outage, a lock held too
// long, a full disk), kept in memory and saved again as soon as the database takes writes.
// Each edit remembers the trajectory's newest event when it was made; the re-save is a
// compare-and-set on it (LabelStore::saveIfUnchanged), so a change someone else made meanwhile
// is never overwritten silently: that edit becomes a conflict for the annotator to settle.
class PendingEdits : public QObject
{
    Q_OBJECT

public:
    explicit PendingEdits(WorkbenchSession *session, QObject *parent = nullptr);

    // A newer edit of the same trajectory replaces the older one but keeps its base: both were
    // made on top of the same stored state.
    void keep(int index, const Annotation &edit, qint64 basedOnEvent);
    std::optional<Annotation> pending(int index) const;
    int count() const { return int(m_edits.size()); }
    // Tries every pending edit now (the timer does so every interval while any is pending).
    void retryNow();
    void setRetryInterval(int ms) { m_timer.setInterval(ms); }
    // Settles a conflict: save this annotator's edit over the newer change, or drop it.
    void resolve(int index, bool keepMine);

Q_SIGNALS:
    void saved(int index, const failurespot::Annotation &stored);
    // The annotator kept the newer change: their edit of `index` was dropped, unsaved.
    void discarded(int index);
    // `mine` could not be re-saved because the trajectory changed meanwhile: `theirs` says how.
    void conflicted(int index, const failurespot::Annotation &mine, const QString &theirs);
    void resolveFailed(const QString &text);

private:
    struct Edit
    {
        Annotation annotation;
        qint64 basedOnEvent = 0;
        bool conflicted = false; // waits for resolve(), not retried
    };

    WorkbenchSession *m_session;
    std::map<int, Edit> m_edits; // by dataset index
    QTimer m_timer;
};

} // namespace failurespot
