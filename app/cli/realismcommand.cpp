#include "command.h"

#include "cliprogress.h"
#include "realismtable.h"
#include "data/dataerror.h"
#include "experiment/realismjson.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonDocument>

#include <atomic>
#include <stdexcept>
#include <memory>

namespace failurespot::cli {

namespace {

// The definitions as docs/method.md states them, short enough for a terminal.
const char kDescription[] =
    "Statistics that decide whether trajectory labels are enough for failure detection, computed the same way on "
    "every file and printed side by side (one column per FILE and per REAL). Every file needs outcomes and "
    "features. Raw features, rows pooled over all trajectories.\n"
    "1 early predictability: SAFE-MLP (runMethod, the experiments' protocol: 30 % of the tasks seen, 60 % of their rollouts "
    "train, the other tasks unseen) trained once per seed; each evaluated trajectory is scored by its max score over "
    "t < max(1, ceil(q m)), m the task's shortest rollout, q in {0.1, 0.25, 0.5, 1} (q = 1 is the protocol's "
    "trajectory AUROC); trajectory AUROC on the seen and the unseen evaluation sets, mean over the seeds where it "
    "is defined (how many in parentheses). n/a when the file has too few tasks for the protocol.\n"
    "2 task share: sum over features of the between-task variance of the rows (each row has its trajectory's "
    "task) / the total variance.\n"
    "3 effective dimension: principal components of the centred rows needed for 90 % of the variance.\n"
    "4 temporal smoothness: median over trajectories with T >= 3 of r = sum_f sum_t (x_t,f - m_f)(x_t+1,f - m_f) "
    "/ sum_f sum_t (x_t,f - m_f)^2, m the trajectory's own mean (white noise ~0, a random walk ~1).\n"
    "5 seen - unseen gap: SAFE-MLP's seen minus unseen trajectory AUROC at q = 1, per seed, then the mean.\n"
    "6 action side: STAC-Single trajectory AUROC of the chunk consistency c_t (from overlapping chunks, or the "
    "file's chunk_mse), max over t < m, every trajectory, no training; and mean c_t of failures / of successes per "
    "decile of t/T (each trajectory's mean in the decile, averaged per outcome), with their mean. n/a without "
    "chunks or chunk_mse, or when chunks do not overlap (H = K) and the file has no chunk_mse.\n"
    "--against: each FILE's statistic is ok when within 7 AUROC points of REAL's (1 at every q, 5, 6's AUROC), "
    "0.1 (2 and 4) or a factor of 2 (3); otherwise off; n/a where either lacks it.";

struct Input
{
    QString path;
    std::unique_ptr<RolloutDataset> dataset;
};

} // namespace

int runRealism(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QString::fromUtf8(kDescription));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout files (or the pi0 JSON-lines folder)"), QStringLiteral("FILE..."));
    const QCommandLineOption against(QStringLiteral("against"), QStringLiteral("real data to compare each FILE with (repeat for several)"),
                                     QStringLiteral("REAL"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print everything as JSON on stdout"));
    const QCommandLineOption seeds(QStringLiteral("seeds"), QStringLiteral("SAFE-MLP seeds (default 3)"), QStringLiteral("N"), QStringLiteral("3"));
    parser.addOptions({against, json, seeds});
    parser.process(arguments);
    bool okSeeds = false;
    RealismOptions options;
    options.seeds = parser.value(seeds).toInt(&okSeeds);
    if (parser.positionalArguments().isEmpty() || !okSeeds || options.seeds < 1) {
        err() << parser.helpText();
        return Usage;
    }
    static std::atomic<bool> cancel{false};
    options.training.cancel = &cancel;
    const QString command = QStringLiteral("realism");
    try {
        // Every input is opened and checked before any training, so a bad REAL fails at once.
        std::vector<Input> inputs;
        for (const QStringList &paths : {parser.positionalArguments(), parser.values(against)})
            for (const QString &path : paths) {
                inputs.push_back({path, openRolloutDataset(path)});
                checkRealismInput(*inputs.back().dataset);
            }
        CliProgress progress(command);
        auto report = progress.callback();
        std::vector<RealismReport> files, reals;
        for (const Input &input : inputs) {
            const QString name = QFileInfo(input.path).fileName();
            RealismReport r = computeRealism(*input.dataset, options, [&](long long done, long long total, const QString &label) {
                const bool go = report(done, total, name + QStringLiteral(": ") + label);
                if (!go)
                    cancel.store(true); // also stops a training in progress between batches
                return go;
            });
            r.path = input.path;
            (files.size() < size_t(parser.positionalArguments().size()) ? files : reals).push_back(std::move(r));
        }
        progress.finish();
        std::vector<RealismComparison> comparisons;
        for (const RealismReport &f : files)
            for (const RealismReport &r : reals)
                comparisons.push_back(compareRealism(f, r));
        if (parser.isSet(json))
            out() << QJsonDocument(realismToJson(files, reals, comparisons)).toJson(QJsonDocument::Indented);
        else
            printRealismTable(out(), files, reals, comparisons);
        out().flush();
        return Ok;
    } catch (const DataError &e) {
        return fail(command, e.text());
    } catch (const std::invalid_argument &e) {
        return fail(command, QString::fromUtf8(e.what()));
    } catch (const Cancelled &) {
        return fail(command, QStringLiteral("cancelled"));
    }
}

} // namespace failurespot::cli
