// Child process for tst_teamload: one annotator of a team, as the workbench drives the store.
//
//   teamworker DB FINGERPRINT ANNOTATOR SECONDS SEED [resilient]
//
// For SECONDS: nextForAnnotator over the dataset's trajectories in store order (every worker
// uses the same ranked list), then a random label consistent with the rollout's recorded
// outcome is saved. Output, one line each, flushed at once:
//   ack <trajectory> <outcome 0|1|2> <t_dev> <t_rec> <save latency> <nextForAnnotator latency>
//       (latencies in microseconds)
//   unsaved <trajectory>           a save failed with Io/Busy and was kept (resilient only)
//   resaved <trajectory> <outcome> <t_dev> <t_rec>   a kept label written after reconnecting
//   error <what>                   anything else (or any failure without `resilient`)
//   done saves=<n> errors=<n> outages=<n> unsaved=<n> exhausted=<0|1>
// `resilient` (the fault test) treats Io and Busy as an outage: wait 100 ms, go on, and write
// the kept labels (retryUnsaved) as soon as the server answers again.
// Exit code: 0, 2 for bad arguments, 3 when an error occurred.
#include "store/labelstore.h"
#include "store/storeerror.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cstdio>
#include <map>
#include <random>
#include <thread>

using namespace failurespot;

namespace {

void printLine(const QString &line)
{
    std::fputs(line.toUtf8().constData(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

QString describe(const Annotation &a)
{
    return QStringLiteral("%1 %2 %3 %4").arg(a.trajectory).arg(int(*a.outcome)).arg(a.tDev).arg(a.tRec);
}

Annotation randomLabel(const QString &dataset, const TrajectoryRecord &t, const QString &annotator, std::mt19937 &rng)
{
    Annotation a;
    a.dataset = dataset;
    a.trajectory = t.key;
    a.annotator = annotator;
    a.status = AnnotationStatus::Labeled;
    const int pick = std::uniform_int_distribution<int>(0, 2)(rng);
    a.outcome = !t.success ? Outcome(pick) : *t.success ? (pick == 0 ? Outcome::CleanSuccess : Outcome::Recovered) : Outcome::Failure;
    if (*a.outcome != Outcome::CleanSuccess)
        a.tDev = std::uniform_int_distribution<int>(0, t.length - 2)(rng);
    if (*a.outcome == Outcome::Recovered)
        a.tRec = std::uniform_int_distribution<int>(a.tDev + 1, t.length - 1)(rng);
    return a;
}

bool isOutage(const StoreError &e)
{
    return e.kind() == StoreError::Io || e.kind() == StoreError::Busy;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() < 6 || args.size() > 7 || (args.size() == 7 && args[6] != QLatin1String("resilient"))) {
        printLine(QStringLiteral("error usage: teamworker DB FINGERPRINT ANNOTATOR SECONDS SEED [resilient]"));
        return 2;
    }
    const QString dataset = args[2], annotator = args[3];
    const qint64 durationMs = qint64(args[4].toDouble() * 1000);
    const bool resilient = args.size() == 7;
    std::mt19937 rng(args[5].toUInt());
    int saves = 0, errors = 0, outages = 0;
    bool exhausted = false;
    try {
        LabelStore store(args[1]);
        QStringList ranked;
        std::map<QString, TrajectoryRecord> records;
        for (const TrajectoryRecord &t : store.trajectories(dataset)) {
            ranked << t.key;
            records[t.key] = t;
        }
        const auto resave = [&] {
            for (const Annotation &a : store.retryUnsaved())
                printLine(QStringLiteral("resaved ") + describe(a));
        };
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < durationMs || (resilient && !store.unsaved().empty() && clock.elapsed() < durationMs + 30000)) {
            try {
                if (!store.unsaved().empty())
                    resave();
                if (clock.elapsed() >= durationMs)
                    continue;
                QElapsedTimer search;
                search.start();
                const std::optional<Claim> next = store.nextForAnnotator(dataset, annotator, ranked);
                const qint64 searchUs = search.nsecsElapsed() / 1000;
                if (!next) {
                    exhausted = true;
                    break;
                }
                const Annotation a = randomLabel(dataset, records[next->trajectory], annotator, rng);
                QElapsedTimer save;
                save.start();
                try {
                    store.save(a);
                } catch (const StoreError &e) {
                    if (resilient && isOutage(e))
                        printLine(QStringLiteral("unsaved ") + a.trajectory);
                    throw;
                }
                ++saves;
                printLine(QStringLiteral("ack %1 %2 %3").arg(describe(a)).arg(save.nsecsElapsed() / 1000).arg(searchUs));
            } catch (const StoreError &e) {
                if (!resilient || !isOutage(e)) {
                    ++errors;
                    printLine(QStringLiteral("error ") + e.text());
                    continue;
                }
                ++outages;
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
        }
        printLine(QStringLiteral("done saves=%1 errors=%2 outages=%3 unsaved=%4 exhausted=%5")
                      .arg(saves).arg(errors).arg(outages).arg(store.unsaved().size()).arg(int(exhausted)));
    } catch (const StoreError &e) {
        printLine(QStringLiteral("error ") + e.text());
        return 3;
    }
    return errors ? 3 : 0;
}
