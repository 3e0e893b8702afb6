#pragma once

#include <QString>

#include <atomic>

class QCommandLineParser;

namespace failurespot {
struct ExperimentOptions;
}

namespace failurespot::cli {

// The preamble the commands share, in one place.

// Prints the command's help on stderr and returns Usage: a command's answer to arguments it
// cannot run with.
int usage(const QCommandLineParser &parser);

// Whether the command got exactly `count` positional arguments.
bool positionals(const QCommandLineParser &parser, qsizetype count);

// Whether a label database exists at `location`. Commands that only read one check this first,
// since opening a missing SQLite path would create an empty database and report "no labels"
// instead of the typo; a server's database (postgresql://) is the server's to report.
bool databaseExists(const QString &location);

// Every method's epochs (MLP, SAFE-MLP, LSTM, fine-tuning) times `factor`, rounded, at least 1:
// what `--epochs X` means for `experiment` and `modes`.
void scaleEpochs(ExperimentOptions &options, double factor);

// The flag Ctrl+C sets while long work runs (runExperimentWork); one per process, so core work
// polling it stops between batches.
std::atomic<bool> &cancelFlag();

} // namespace failurespot::cli
