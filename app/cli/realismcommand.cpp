#include "command.h"
#include "commandoptions.h"

#include "cliprogress.h"
#include "datasetoption.h"
#include "realismtable.h"
#include "data/dataerror.h"
#include "experiment/realismjson.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <memory>

namespace failurespot::cli {

namespace {

// The definitions as docs/method.md states them, short enough for a terminal.
const char kDescription[] =
    "Statistics that decide whether trajectory labels are enough for failure detection, computed the same way on "
    "every file and printed side by side (one column per FILE, per --replicates group and per REAL), each with a 95 % "
    "interval. Every file needs outcomes and features. Raw features, rows pooled over all trajectories.\n"
    "1 early predictability: SAFE-MLP (runMethod, the experiments' protocol: 30 % of the tasks seen, 60 % of their rollouts "
    "train, the other tasks unseen; a one-task file splits its rollouts instead, 60 % train, 40 % held out) trained once "
    "per seed; each evaluated trajectory is scored by its max score over t < max(1, ceil(q m)), m the task's shortest "
    "rollout, q in {0.1, 0.25, 0.5, 1} (q = 1 is the protocol's trajectory AUROC); trajectory AUROC on the seen (held-out) "
    "and the unseen evaluation sets, mean over the seeds where it is defined (how many in parentheses); unseen is "
    "n/a (one task) for a one-task file.\n"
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
    "Intervals (95 %): 1 and 5 the t-interval over the seeds (mean +- t s / sqrt(n)); 2, 3, 4 and 6 the value +- 1.96 "
    "standard deviations of 200 bootstrap resamples of the file's tasks (of its trajectories when it has one task), seed 0.\n"
    "--replicates A,B,C: files of one source (the same simulator made with different `simulate --seed`) pooled into "
    "one column: 1 and 5 over every replicate's seeds, 2, 3, 4 and 6 the mean over the replicates with the bootstrap "
    "of that mean. A simulator claim needs at least 3 simulator seeds.\n"
    "--against: a FILE's statistic is consistent with REAL's when REAL's value lies inside FILE's interval or FILE's "
    "value inside REAL's (the table says which: both, real in file, file in real), inconsistent when neither; n/a "
    "where either lacks the statistic or neither has an interval.";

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
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout files (or the pi0 JSON-lines folder)"), QStringLiteral("[FILE...]"));
    const QCommandLineOption against(QStringLiteral("against"), QStringLiteral("real data to compare each FILE with (repeat for several)"),
                                     QStringLiteral("REAL"));
    const QCommandLineOption replicates(QStringLiteral("replicates"),
                                        QStringLiteral("comma-separated files of one source (simulate --seed S), pooled into one column "
                                                       "(repeat for several sources)"),
                                        QStringLiteral("A,B,..."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print everything as JSON on stdout"));
    const QCommandLineOption markdown(QStringLiteral("markdown"), QStringLiteral("print the table as Markdown"));
    const QCommandLineOption seeds(QStringLiteral("seeds"), QStringLiteral("SAFE-MLP seeds (default 3)"), QStringLiteral("N"), QStringLiteral("3"));
    parser.addOptions({against, replicates, json, markdown, seeds, featuresOption()});
    parser.process(arguments);
    bool okSeeds = false;
    RealismOptions options;
    options.seeds = parser.value(seeds).toInt(&okSeeds);
    // Each column: its files (one, or a group of replicates).
    std::vector<QStringList> columns;
    for (const QString &path : parser.positionalArguments())
        columns.push_back({path});
    for (const QString &group : parser.values(replicates))
        columns.push_back(group.split(u',', Qt::SkipEmptyParts));
    const size_t fileColumns = columns.size();
    for (const QString &path : parser.values(against))
        columns.push_back({path});
    const bool emptyGroup = std::any_of(columns.begin(), columns.end(), [](const QStringList &c) { return c.isEmpty(); });
    if (fileColumns == 0 || emptyGroup || !okSeeds || options.seeds < 1 || (parser.isSet(json) && parser.isSet(markdown)))
        return usage(parser);
    std::atomic<bool> &cancel = cancelFlag();
    options.training.cancel = &cancel;
    const QString command = QStringLiteral("realism");
    try {
        // Every input is opened and checked before any training, so a bad REAL fails at once.
        std::vector<std::vector<Input>> inputs(columns.size());
        for (size_t c = 0; c < columns.size(); ++c) {
            std::vector<const RolloutDataset *> group;
            for (const QString &path : columns[c]) {
                inputs[c].push_back({path, openDataset(parser, path)});
                checkRealismInput(*inputs[c].back().dataset);
                group.push_back(inputs[c].back().dataset.get());
            }
            checkRealismReplicates(group);
        }
        CliProgress progress(command);
        auto report = progress.callback();
        std::vector<RealismSource> files, reals;
        for (size_t c = 0; c < inputs.size(); ++c) {
            RealismSource source;
            for (const Input &input : inputs[c]) {
                const QString name = QFileInfo(input.path).fileName();
                RealismReport r = computeRealism(*input.dataset, options, [&](long long done, long long total, const QString &label) {
                    const bool go = report(done, total, name + QStringLiteral(": ") + label);
                    if (!go)
                        cancel.store(true); // also stops a training in progress between batches
                    return go;
                });
                r.path = input.path;
                source.replicates.push_back(std::move(r));
            }
            source.name = columns[c].join(u'+');
            (c < fileColumns ? files : reals).push_back(std::move(source));
        }
        progress.finish();
        std::vector<RealismComparison> comparisons;
        for (const RealismSource &f : files)
            for (const RealismSource &r : reals)
                comparisons.push_back(compareRealism(f, r));
        if (parser.isSet(json))
            out() << QJsonDocument(realismToJson(files, reals, comparisons)).toJson(QJsonDocument::Indented);
        else if (parser.isSet(markdown))
            printRealismMarkdown(out(), files, reals, comparisons);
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
