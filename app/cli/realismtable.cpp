#include "realismtable.h"

#include <QFileInfo>

#include <cmath>

namespace failurespot::cli {

namespace {

const char kLegend[] =
    "AUROCs in points. Each value with its 95 % interval: 1 and 5 the t-interval over the SAFE-MLP seeds where "
    "the value is defined (how many in parentheses; a group of replicates pools every replicate's seeds); 2, 3, 4 "
    "and 6 the value +- 1.96 bootstrap standard deviations over the units of the row \"bootstrap units\". "
    "-- undefined, n/a not applicable. Verdict against a REAL: both, \"real in file\" (REAL's value in FILE's "
    "interval) or \"file in real\" (FILE's value in REAL's interval) are consistent; neither is inconsistent.";

QString shortName(const QString &path)
{
    const QString name = QFileInfo(path).fileName();
    return name.isEmpty() ? path : name; // a folder given with a trailing slash
}

// A group of replicates is named by its files, joined with '+'.
QString sourceName(const RealismSource &s)
{
    QStringList names;
    for (const RealismReport &r : s.replicates)
        names << shortName(r.path);
    return names.join(u'+');
}

QString number(const RealismEntry &e, double v)
{
    switch (e.format) {
    case RealismEntry::Auroc:
        return QString::number(100.0 * v, 'f', 1);
    case RealismEntry::Share:
        return QString::number(v, 'f', 3);
    case RealismEntry::Count:
        return v == std::floor(v) && std::abs(v) < 1e15 ? QString::number(qint64(v)) : QString::number(v, 'f', 1);
    case RealismEntry::Ratio:
        break;
    }
    return QString::number(v, 'f', 2);
}

QString formatValue(const RealismEntry &e)
{
    if (!e.applicable) // kNotApplicableUnseen says why in the cell; other reasons are listed below the table
        return e.reason.startsWith(QLatin1String("n/a")) ? e.reason : QStringLiteral("n/a");
    QString s = std::isnan(e.value) ? QStringLiteral("--") : number(e, e.value);
    if (e.interval.defined()) {
        // A count's interval to a tenth: value +- 1.96 sd is rarely a whole number.
        const auto end = [&](double v) { return e.format == RealismEntry::Count ? QString::number(v, 'f', 1) : number(e, v); };
        s += QStringLiteral(" [%1, %2]").arg(end(e.interval.low), end(e.interval.high));
    }
    if (e.definedSeeds >= 0)
        s += QStringLiteral(" (%1)").arg(e.definedSeeds);
    return s;
}

struct Table
{
    std::vector<QStringList> rows; // the first is the header
    QStringList notes;             // below the table, one paragraph or list item each
};

Table makeTable(const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals, const std::vector<RealismComparison> &comparisons)
{
    std::vector<const RealismSource *> all;
    for (const auto *list : {&files, &reals})
        for (const RealismSource &s : *list)
            all.push_back(&s);
    std::vector<std::vector<RealismEntry>> entries;
    for (const RealismSource *s : all)
        entries.push_back(realismEntries(*s));

    Table t;
    QStringList header{QStringLiteral("statistic")};
    for (const RealismSource *s : all)
        header << sourceName(*s);
    // comparisons[i] is files[i / reals.size()] against reals[i % reals.size()].
    const auto pairName = [&](size_t i) {
        return std::pair{sourceName(files[i / reals.size()]), sourceName(reals[i % reals.size()])};
    };
    for (size_t i = 0; i < comparisons.size(); ++i)
        header << (files.size() == 1 ? QStringLiteral("vs %1").arg(pairName(i).second) : QStringLiteral("%1 vs %2").arg(pairName(i).first, pairName(i).second));
    t.rows.push_back(header);
    QStringList replicates{QStringLiteral("replicate files")}, size{QStringLiteral("trajectories/failures/tasks")},
        width{QStringLiteral("features F, rows")}, units{QStringLiteral("bootstrap units (2, 3, 4, 6)")};
    for (const RealismSource *s : all) {
        int trajectories = 0, failures = 0;
        long long rows = 0;
        for (const RealismReport &r : s->replicates) {
            trajectories += r.trajectories;
            failures += r.failures;
            rows += r.rows;
        }
        const RealismReport &first = s->replicates.front();
        replicates << QString::number(s->replicates.size());
        size << QStringLiteral("%1/%2/%3").arg(trajectories).arg(failures).arg(first.tasks);
        width << QStringLiteral("%1, %2").arg(first.featureDim).arg(rows);
        units << (first.resamples.values.empty() ? QStringLiteral("none")
                                                 : QStringLiteral("%1 %2").arg(first.resamples.units).arg(first.resamples.unit));
    }
    for (QStringList *row : {&replicates, &size, &width, &units}) {
        while (row->size() < header.size())
            *row << QString();
        t.rows.push_back(*row);
    }
    for (size_t k = 0; k < entries.front().size(); ++k) {
        QStringList row{entries.front()[k].label};
        for (const auto &e : entries)
            row << formatValue(e[k]);
        for (const RealismComparison &c : comparisons)
            row << realismChecksName(c.verdicts[k].second, c.checks[k]);
        t.rows.push_back(row);
    }

    QString deciles = QStringLiteral("6 mean c_t of failures / of successes per decile of t/T (mean over replicates):");
    for (const RealismSource *s : all) {
        QStringList cells;
        for (size_t b = 0; b < 10; ++b) {
            double v = 0.0;
            for (const RealismReport &r : s->replicates)
                v += r.action.ratio[b] / double(s->replicates.size());
            cells << (!s->replicates.front().action.applicable ? QStringLiteral("n/a")
                      : std::isnan(v)                         ? QStringLiteral("--")
                                                              : QString::number(v, 'f', 2));
        }
        deciles += QStringLiteral(" %1: %2;").arg(sourceName(*s), cells.join(u' '));
    }
    deciles.chop(1);
    t.notes << deciles;
    for (size_t i = 0; i < all.size(); ++i) {
        QStringList why; // each distinct reason once, with the rows it applies to
        for (const RealismEntry &e : entries[i])
            if (!e.applicable && !why.contains(e.reason) && !e.reason.startsWith(QLatin1String("n/a")))
                why << e.reason;
        for (const QString &reason : why) {
            QStringList keys;
            for (const RealismEntry &e : entries[i])
                if (!e.applicable && e.reason == reason)
                    keys << e.key;
            t.notes << QStringLiteral("%1: %2 n/a: %3").arg(sourceName(*all[i]), keys.join(QStringLiteral(", ")), reason);
        }
    }
    for (size_t i = 0; i < comparisons.size(); ++i) {
        const RealismComparison &c = comparisons[i];
        int both = 0, realInFile = 0, fileInReal = 0;
        for (size_t k = 0; k < c.verdicts.size(); ++k) {
            if (c.verdicts[k].second != RealismVerdict::Consistent)
                continue;
            both += c.checks[k].realInFile && c.checks[k].fileInReal;
            realInFile += c.checks[k].realInFile && !c.checks[k].fileInReal;
            fileInReal += !c.checks[k].realInFile && c.checks[k].fileInReal;
        }
        QString line = QStringLiteral("summary %1 vs %2: %3 of %4 compared statistics consistent (%5 both, %6 real in file only, %7 file in real only)")
                           .arg(pairName(i).first, pairName(i).second)
                           .arg(c.consistent)
                           .arg(c.consistent + c.inconsistent)
                           .arg(both)
                           .arg(realInFile)
                           .arg(fileInReal);
        if (c.inconsistent > 0)
            line += QStringLiteral("; inconsistent: ") + c.inconsistentKeys.join(QStringLiteral(", "));
        if (c.notAvailable > 0)
            line += QStringLiteral("; %1 n/a").arg(c.notAvailable);
        t.notes << line;
    }
    if (!comparisons.empty())
        for (const RealismSource &s : files)
            if (s.replicates.size() < 3)
                t.notes << QStringLiteral("note: %1 has %2 replicate file(s); a simulator claim needs at least 3 simulator seeds "
                                          "(--replicates A,B,C of `simulate --seed` files)")
                               .arg(sourceName(s))
                               .arg(s.replicates.size());
    return t;
}

} // namespace

void printRealismTable(QTextStream &stream, const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                       const std::vector<RealismComparison> &comparisons)
{
    const Table t = makeTable(files, reals, comparisons);
    // Columns are as wide as their widest cell plus two spaces, so no value runs into the next.
    std::vector<qsizetype> widths(size_t(t.rows.front().size()), 0);
    for (const QStringList &row : t.rows)
        for (qsizetype c = 0; c < row.size(); ++c)
            widths[size_t(c)] = std::max(widths[size_t(c)], row[c].size());
    stream << kLegend << '\n';
    for (const QStringList &row : t.rows) {
        QString line;
        for (qsizetype c = 0; c < row.size(); ++c)
            line += c + 1 < row.size() ? row[c].leftJustified(widths[size_t(c)] + 2) : row[c];
        stream << line.trimmed() << '\n';
    }
    for (const QString &note : t.notes)
        stream << '\n' << note;
    stream << '\n';
}

void printRealismMarkdown(QTextStream &stream, const std::vector<RealismSource> &files, const std::vector<RealismSource> &reals,
                          const std::vector<RealismComparison> &comparisons)
{
    const Table t = makeTable(files, reals, comparisons);
    stream << kLegend << "\n\n";
    const auto row = [&](const QStringList &cells) { stream << "| " << cells.join(QStringLiteral(" | ")) << " |\n"; };
    row(t.rows.front());
    QStringList rule;
    for (qsizetype c = 0; c < t.rows.front().size(); ++c)
        rule << (c == 0 ? QStringLiteral("---") : QStringLiteral("---:"));
    row(rule);
    for (size_t r = 1; r < t.rows.size(); ++r)
        row(t.rows[r]);
    stream << '\n';
    for (const QString &note : t.notes)
        stream << "- " << note << '\n';
}

} // namespace failurespot::cli
