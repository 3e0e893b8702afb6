// Preloaded in a ThreadSanitizer tree (cmake/FsSanitizers.cmake). Qt 6.4's QProcess starts its
// child with clone(CLONE_VM | CLONE_VFORK) (forkfd's vfork semantics), and GCC 12's
// ThreadSanitizer takes every clone for a fork: its child-side bookkeeping then runs in the
// parent's memory, on the parent's thread state. From then on the thread that started the
// process is not checked at all (a plain race after a QProcess::start goes unreported), and a
// thread started later dies with "starting new threads after multi-threaded fork is not
// supported". Without CLONE_VM the child gets its own copy of the memory, which is what the
// runtime expects; CLONE_VFORK still holds the parent until the child has exec'd, and the child
// only execs or exits, so the program sees no difference.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <sched.h>
#include <stdarg.h>
#include <sys/types.h>

typedef int (*CloneFunction)(int (*)(void *), void *, int, void *, pid_t *, void *, pid_t *);

int clone(int (*function)(void *), void *stack, int flags, void *argument, ...)
{
    static CloneFunction next; // the runtime's interceptor, which calls glibc's clone
    if (!next)
        next = (CloneFunction)dlsym(RTLD_NEXT, "clone");
    va_list rest;
    va_start(rest, argument);
    pid_t *parentTid = va_arg(rest, pid_t *);
    void *tls = va_arg(rest, void *);
    pid_t *childTid = va_arg(rest, pid_t *);
    va_end(rest);
    if ((flags & CLONE_VM) && (flags & CLONE_VFORK) && !(flags & CLONE_THREAD))
        flags &= ~CLONE_VM;
    return next(function, stack, flags, argument, parentTid, tls, childTid);
}
