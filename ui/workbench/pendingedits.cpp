#include "pendingedits.h"

#include "workbenchsession.h"
#include "workbenchtext.h"

#include "store/storeerror.h"

#include <algorithm>

namespace failurespot {

namespace {
constexpr int kRetryIntervalMs = 2000;
}

PendingEdits::PendingEdits(WorkbenchSession *session, QObject *parent) : QObject(parent), m_session(session)
{
    m_timer.setInterval(kRetryIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &PendingEdits::retryNow);
}

void PendingEdits::keep(int index, const Annotation &edit, qint64 basedOnEvent)
{
    const auto it = m_edits.find(index);
    if (it != m_edits.end()) {
        it->second.annotation = edit;
        it->second.conflicted = false;
    } else {
        m_edits[index] = {edit, basedOnEvent, false};
    }
    m_timer.start();
}

std::optional<Annotation> PendingEdits::pending(int index) const
{
    const auto it = m_edits.find(index);
    return it == m_edits.end() ? std::nullopt : std::optional(it->second.annotation);
}

void PendingEdits::retryNow()
{
    for (auto it = m_edits.begin(); it != m_edits.end();) {
        Edit &e = it->second;
        if (e.conflicted) {
            ++it;
            continue;
        }
        try {
            const Annotation stored = m_session->saveIfUnchanged(e.annotation, e.basedOnEvent);
            const int index = it->first;
            it = m_edits.erase(it);
            Q_EMIT saved(index, stored);
        } catch (const StoreError &error) {
            const bool passing = error.kind() == StoreError::Busy || error.kind() == StoreError::Io ||
                                 error.kind() == StoreError::ReadOnly;
            if (passing)
                break; // still unreachable: the next tick tries again, oldest first
            if (error.kind() != StoreError::Conflict) {
                // Refused for good (the trajectory is gone from the database, say): retrying
                // would never end; say so instead.
                it = m_edits.erase(it);
                Q_EMIT resolveFailed(error.text());
                continue;
            }
            e.conflicted = true;
            Q_EMIT conflicted(it->first, e.annotation, describeNewestChange(*m_session, it->first));
            ++it;
        }
    }
    if (std::none_of(m_edits.begin(), m_edits.end(), [](const auto &e) { return !e.second.conflicted; }))
        m_timer.stop();
}

void PendingEdits::resolve(int index, bool keepMine)
{
    const auto it = m_edits.find(index);
    if (it == m_edits.end())
        return;
    const Annotation mine = it->second.annotation;
    m_edits.erase(it);
    if (!keepMine) {
        Q_EMIT discarded(index);
        return;
    }
    try {
        Q_EMIT saved(index, m_session->save(mine));
    } catch (const StoreError &error) {
        Q_EMIT resolveFailed(error.text());
    }
}

} // namespace failurespot
