#include "experimentrunreport.h"

#include "cliprogress.h"
#include "command.h"
#include "data/dataerror.h"

namespace failurespot::cli {

int runExperimentWork(std::atomic<bool> &cancel, const QString &whatIsKept,
                      const std::function<int(const ProgressCallback &, const std::function<void()> &)> &work)
{
    try {
        CliProgress progress(QStringLiteral("experiment"));
        auto report = progress.callback();
        return work(
            [&](long long done, long long total, const QString &label) {
                const bool go = report(done, total, label);
                if (!go)
                    cancel.store(true);
                return go;
            },
            [&] { progress.finish(); });
    } catch (const DataError &e) {
        return fail(QStringLiteral("experiment"), e.text());
    } catch (const Cancelled &) {
        return fail(QStringLiteral("experiment"), QStringLiteral("cancelled; finished %1 are kept and a rerun resumes").arg(whatIsKept));
    }
}

void reportExperimentRun(const ExperimentRun &run, const ShardSpec &shard, const QString &outputDir)
{
    for (const QString &c : run.corrupt)
        err() << "failurespot-cli experiment: recomputed " << c << "\n";
    for (const QString &l : run.loading)
        err() << "failurespot-cli experiment: loaded " << l << "\n";
    err() << "failurespot-cli experiment: " << run.computed << " cells computed, " << run.kept << " kept";
    if (!shard.isWhole())
        err() << " (shard " << shard.text() << "; " << run.otherShards << " missing cells belong to other shards)";
    err() << Qt::endl;
    if (run.otherShards > 0)
        out() << "shard " << shard.text() << " done; when every shard is, build the results with: failurespot-cli experiment merge "
              << outputDir << " -o " << outputDir << Qt::endl;
}

} // namespace failurespot::cli
