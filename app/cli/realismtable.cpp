#include "realismtable.h"

#include <QFileInfo>

#include <cmath>

namespace failurespot::cli {

namespace {

QString shortName(const QString &path)
{
    const QString name = QFileInfo(path).fileName();
    return name.isEmpty() ? path : name; // a folder given with a trailing slash
}

QString formatValue(const RealismEntry &e)
{
    if (!e.applicable)
        return QStringLiteral("n/a");
    if (std::isnan(e.value))
        return QStringLiteral("--");
    QString s;
    switch (e.format) {
    case RealismEntry::Auroc:
        s = QString::number(100.0 * e.value, 'f', 1);
        break;
    case RealismEntry::Share:
        s = QString::number(e.value, 'f', 3);
        break;
    case RealismEntry::Count:
        s = QString::number(qint64(e.value));
        break;
    case RealismEntry::Ratio:
        s = QString::number(e.value, 'f', 2);
        break;
    }
    if (e.definedSeeds >= 0)
        s += QStringLiteral(" (%1)").arg(e.definedSeeds);
    return s;
}

// Columns are as wide as their widest cell plus two spaces, so no value runs into the next.
void printRow(QTextStream &stream, const QStringList &cells, const std::vector<qsizetype> &widths)
{
    QString line;
    for (qsizetype c = 0; c < cells.size(); ++c)
        line += c + 1 < cells.size() ? cells[c].leftJustified(widths[size_t(c)] + 2) : cells[c];
    stream << line << '\n';
}

} // namespace

void printRealismTable(QTextStream &stream, const std::vector<RealismReport> &files, const std::vector<RealismReport> &reals,
                       const std::vector<RealismComparison> &comparisons)
{
    std::vector<const RealismReport *> all;
    for (const auto *list : {&files, &reals})
        for (const RealismReport &r : *list)
            all.push_back(&r);
    std::vector<std::vector<RealismEntry>> entries;
    for (const RealismReport *r : all)
        entries.push_back(realismEntries(*r));

    std::vector<QStringList> rows;
    QStringList header{QStringLiteral("statistic")};
    for (const RealismReport *r : all)
        header << shortName(r->path);
    for (const RealismComparison &c : comparisons)
        header << (files.size() == 1 ? QStringLiteral("vs %1").arg(shortName(c.real))
                                     : QStringLiteral("%1 vs %2").arg(shortName(c.file), shortName(c.real)));
    rows.push_back(header);
    QStringList size{QStringLiteral("trajectories/failures/tasks")}, width{QStringLiteral("features F, rows")};
    for (const RealismReport *r : all) {
        size << QStringLiteral("%1/%2/%3").arg(r->trajectories).arg(r->failures).arg(r->tasks);
        width << QStringLiteral("%1, %2").arg(r->featureDim).arg(r->rows);
    }
    rows.push_back(size);
    rows.push_back(width);
    for (size_t k = 0; k < entries.front().size(); ++k) {
        QStringList row{entries.front()[k].label};
        for (const auto &e : entries)
            row << formatValue(e[k]);
        for (const RealismComparison &c : comparisons) {
            QString verdict;
            for (const auto &[key, v] : c.verdicts)
                if (key == entries.front()[k].key)
                    verdict = realismVerdictName(v);
            row << verdict;
        }
        rows.push_back(row);
    }
    std::vector<qsizetype> widths(size_t(header.size()), 0);
    for (const QStringList &row : rows)
        for (qsizetype c = 0; c < row.size(); ++c)
            widths[size_t(c)] = std::max(widths[size_t(c)], row[c].size());
    stream << "AUROCs in points; SAFE-MLP rows are means over the seeds where they are defined (how many in "
              "parentheses); -- undefined, n/a not applicable\n";
    for (const QStringList &row : rows)
        printRow(stream, row, widths);

    stream << "\n6 mean c_t of failures / of successes per decile of t/T:\n";
    for (const RealismReport *r : all) {
        QStringList cells;
        for (double v : r->action.ratio)
            cells << (!r->action.applicable ? QStringLiteral("n/a") : std::isnan(v) ? QStringLiteral("--") : QString::number(v, 'f', 2));
        stream << "  " << shortName(r->path) << ": " << cells.join(u' ') << '\n';
    }
    QStringList reasons;
    for (const RealismReport *r : all) {
        if (!r->early.applicable)
            reasons << QStringLiteral("  %1: 1 and 5 n/a: %2").arg(shortName(r->path), r->early.reason);
        if (!r->action.applicable)
            reasons << QStringLiteral("  %1: 6 n/a: %2").arg(shortName(r->path), r->action.reason);
    }
    if (!reasons.isEmpty())
        stream << "\nnot applicable:\n" << reasons.join(u'\n') << '\n';
    for (const RealismComparison &c : comparisons) {
        stream << QStringLiteral("\nsummary %1 vs %2: %3 of %4 compared statistics ok")
                      .arg(shortName(c.file), shortName(c.real))
                      .arg(c.ok)
                      .arg(c.ok + c.off);
        if (c.off > 0)
            stream << "; off: " << c.offKeys.join(QStringLiteral(", "));
        if (c.notAvailable > 0)
            stream << QStringLiteral("; %1 n/a").arg(c.notAvailable);
    }
    if (!comparisons.empty())
        stream << '\n';
}

} // namespace failurespot::cli
