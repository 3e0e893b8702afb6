#pragma once

// QMetaObject::invokeMethod(receiver, functor, Qt::QueuedConnection), with the ordering that Qt
// makes between the posting thread and the receiver's thread visible to ThreadSanitizer.
//
// Qt hands a queued call over under its own mutex inside libQt6Core, which Debian builds without
// the sanitizer, so in build-tsan/ the runtime sees the poster build the call (the functor and
// its captures) and the receiver's thread read it with nothing ordering the two, and reports a
// race that is not one (tst_retrainingcontroller: the retraining job handed to its thread). Under
// ThreadSanitizer the poster therefore holds a mutex that the runtime does see while Qt posts the
// call, and the receiver takes it before running the call; in every other build this is
// invokeMethod itself.

#include <QMetaObject>
#include <QObject>

#include <mutex>
#include <utility>

namespace failurespot {

#if defined(__SANITIZE_THREAD__)
inline std::mutex &queuedCallHandover()
{
    static std::mutex handover;
    return handover;
}
#endif

template <typename Functor>
void invokeQueued(QObject *receiver, Functor &&functor)
{
#if defined(__SANITIZE_THREAD__)
    const std::lock_guard posting(queuedCallHandover());
    QMetaObject::invokeMethod(receiver, [call = std::forward<Functor>(functor)]() mutable {
        { const std::lock_guard received(queuedCallHandover()); }
        call();
    }, Qt::QueuedConnection);
#else
    QMetaObject::invokeMethod(receiver, std::forward<Functor>(functor), Qt::QueuedConnection);
#endif
}

} // namespace failurespot
