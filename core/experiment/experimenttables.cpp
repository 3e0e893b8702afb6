#include "experimenttables.h"

#include "experiment/experimentmethods.h"
#include "experiment/experimentsplit.h"

#include <QJsonArray>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <map>

namespace failurespot {

namespace {

const QStringList kMetricKeys = {QStringLiteral("trajectory_auroc"), QStringLiteral("trajectory_auroc_full_length"),
                                 QStringLiteral("timestamp_auroc"), QStringLiteral("timestamp_auroc_before_task_min_step")};
const QStringList kAlphaKeys = {QStringLiteral("balanced_accuracy"), QStringLiteral("tpr_timestep"), QStringLiteral("tnr_timestep"),
                                QStringLiteral("tpr_trajectory"), QStringLiteral("tnr_trajectory"), QStringLiteral("mean_detected_onset"),
                                QStringLiteral("mean_annotated_onset")};

QJsonObject summary(const std::vector<double> &values)
{
    QJsonArray all;
    double sum = 0;
    int n = 0;
    for (double v : values) {
        all.append(std::isnan(v) ? QJsonValue() : QJsonValue(v));
        if (!std::isnan(v)) {
            sum += v;
            ++n;
        }
    }
    // "count": the seeds whose value is defined; an undefined AUROC (null) is left out of the
    // mean and std rather than counted as 0 or 0.5.
    if (n == 0)
        return QJsonObject{{QStringLiteral("mean"), QJsonValue()}, {QStringLiteral("std"), QJsonValue()},
                           {QStringLiteral("count"), 0}, {QStringLiteral("values"), all}};
    const double mean = sum / n;
    double var = 0;
    for (double v : values)
        if (!std::isnan(v))
            var += (v - mean) * (v - mean);
    // Population standard deviation over the seeds (numpy's default).
    return QJsonObject{{QStringLiteral("mean"), mean}, {QStringLiteral("std"), std::sqrt(var / n)},
                       {QStringLiteral("count"), n}, {QStringLiteral("values"), all}};
}

double value(const QJsonValue &v)
{
    return v.isDouble() ? v.toDouble() : std::nan("");
}

} // namespace

QJsonObject aggregateResults(const QJsonObject &cells, int seeds)
{
    QJsonObject datasets;
    for (auto d = cells.begin(); d != cells.end(); ++d) {
        QJsonObject methods;
        const QJsonObject byMethod = d.value().toObject();
        for (auto m = byMethod.begin(); m != byMethod.end(); ++m) {
            const QJsonObject bySeed = m.value().toObject();
            bool applicable = true, singleTask = false;
            QString note;
            std::map<QString, std::vector<double>> metrics;
            std::map<QString, std::map<int, std::vector<double>>> alphas; // "unseen.balanced_accuracy" -> alpha index -> values
            std::vector<double> alphaValues;
            for (auto s = bySeed.begin(); s != bySeed.end(); ++s) {
                const QJsonObject cell = s.value().toObject();
                applicable = applicable && cell.value(QStringLiteral("applicable")).toBool(true);
                singleTask = singleTask || cell.value(QStringLiteral("single_task")).toBool();
                note = cell.value(QStringLiteral("note")).toString();
                for (const QString &split : {QStringLiteral("seen"), QStringLiteral("unseen")}) {
                    const QJsonObject part = cell.value(split).toObject();
                    // Cells of older runs hold {"error"} where an AUROC was undefined.
                    const bool undefined = part.contains(QStringLiteral("error"));
                    for (const QString &key : kMetricKeys)
                        if (part.contains(key) || undefined)
                            metrics[split + u'.' + key].push_back(value(part.value(key)));
                    const QJsonArray a = part.value(QStringLiteral("alphas")).toArray();
                    for (int k = 0; k < a.size(); ++k) {
                        const QJsonObject row = a[k].toObject();
                        if (split == QLatin1String("unseen") && int(alphaValues.size()) <= k)
                            alphaValues.push_back(row.value(QStringLiteral("alpha")).toDouble());
                        for (const QString &key : kAlphaKeys)
                            alphas[split + u'.' + key][k].push_back(value(row.value(key)));
                    }
                }
            }
            QJsonObject summaryMetrics;
            for (const auto &[key, values] : metrics)
                summaryMetrics.insert(key, summary(values));
            QJsonObject entry{{QStringLiteral("applicable"), applicable}, {QStringLiteral("note"), note}, {QStringLiteral("metrics"), summaryMetrics}};
            if (singleTask)
                entry.insert(QStringLiteral("single_task"), true);
            for (const QString &split : {QStringLiteral("seen"), QStringLiteral("unseen")}) {
                QJsonArray rows;
                for (size_t k = 0; k < alphaValues.size(); ++k) {
                    QJsonObject row{{QStringLiteral("alpha"), alphaValues[k]}};
                    for (const QString &key : kAlphaKeys)
                        row.insert(key, summary(alphas[split + u'.' + key][int(k)]));
                    rows.append(row);
                }
                if (!rows.isEmpty())
                    entry.insert(split + QStringLiteral("_alphas"), rows);
            }
            methods.insert(m.key(), entry);
        }
        datasets.insert(d.key(), methods);
    }
    return QJsonObject{{QStringLiteral("datasets"), datasets}, {QStringLiteral("seeds"), seeds}};
}

namespace {

struct Cell
{
    double mean = std::nan("");
    double std = std::nan("");
    int count = 0; // seeds with a defined value
    int seeds = 0; // seeds run
    bool notApplicable = false; // an unseen number of a single-task dataset

    // " (4/5)" when some seeds had no defined value, so a mean over fewer seeds says so.
    QString seedsSuffix() const
    {
        return count < seeds ? QStringLiteral(" (%1/%2)").arg(count).arg(seeds) : QString();
    }
};

Cell cellOf(const QJsonObject &method, const QString &key)
{
    const QJsonObject m = method.value(QStringLiteral("metrics")).toObject().value(key).toObject();
    const int seeds = int(m.value(QStringLiteral("values")).toArray().size());
    const bool notApplicable = method.value(QStringLiteral("single_task")).toBool() && key.startsWith(QLatin1String("unseen"));
    return {value(m.value(QStringLiteral("mean"))), value(m.value(QStringLiteral("std"))),
            m.value(QStringLiteral("count")).toInt(seeds), seeds, notApplicable};
}

// The mean of two columns (the ablation's averages), over the seeds both define.
Cell average(const Cell &a, const Cell &b)
{
    return {(a.mean + b.mean) / 2, std::nan(""), std::min(a.count, b.count), std::max(a.seeds, b.seeds),
            a.notApplicable || b.notApplicable};
}

// Formats one column: best bold, second underlined (ties share the rank).
QStringList column(const std::vector<Cell> &cells, bool withStd)
{
    std::vector<double> sorted;
    for (const Cell &c : cells)
        if (!std::isnan(c.mean))
            sorted.push_back(c.mean);
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    QStringList out;
    for (const Cell &c : cells) {
        if (c.notApplicable) {
            out << QString::fromLatin1(kNotApplicableUnseen);
            continue;
        }
        if (std::isnan(c.mean)) {
            out << QStringLiteral("--");
            continue;
        }
        QString text = QString::number(100.0 * c.mean, 'f', 1);
        if (withStd && !std::isnan(c.std))
            text += QStringLiteral(" ± ") + QString::number(100.0 * c.std, 'f', 1);
        text += c.seedsSuffix();
        if (!sorted.empty() && c.mean == sorted[0])
            text = QStringLiteral("**") + text + QStringLiteral("**");
        else if (sorted.size() > 1 && c.mean == sorted[1])
            text = QStringLiteral("<u>") + text + QStringLiteral("</u>");
        out << text;
    }
    return out;
}

void table(QTextStream &s, const QStringList &header, const QStringList &rowNames, const std::vector<std::vector<Cell>> &columns, bool withStd)
{
    s << "| " << header.join(QStringLiteral(" | ")) << " |\n|";
    for (int i = 0; i < header.size(); ++i)
        s << (i == 0 ? "---|" : "---:|");
    s << "\n";
    std::vector<QStringList> formatted;
    for (const auto &c : columns)
        formatted.push_back(column(c, withStd));
    for (int r = 0; r < rowNames.size(); ++r) {
        s << "| " << rowNames[r];
        for (const auto &f : formatted)
            s << " | " << f[r];
        s << " |\n";
    }
    s << "\n";
}

} // namespace

QString renderTables(const QJsonObject &results, const QString &which)
{
    QString text;
    QTextStream s(&text);
    // Datasets in the order the user gave them (the paper's: pi0, pi0-FAST, OpenVLA).
    const QJsonObject all = results.value(QStringLiteral("datasets")).toObject();
    QStringList order;
    for (const QJsonValue &v : results.value(QStringLiteral("dataset_order")).toArray())
        order << v.toString();
    for (const QString &k : all.keys())
        if (!order.contains(k))
            order << k;
    struct Entry
    {
        QString name;
        QJsonObject methods;
    };
    std::vector<Entry> datasets;
    for (const QString &k : order)
        datasets.push_back({k, all.value(k).toObject()});
    const int seeds = results.value(QStringLiteral("seeds")).toInt();
    s << "# Results\n\nAUROC in %, mean ± standard deviation over " << seeds
      << " seeds (task split, data split, initialisation); best of each column bold, second underlined; "
         "-- = not applicable or undefined; (k/n) = defined for only k of the n seeds (an evaluation split without a failure "
         "or without a success has no AUROC), the mean and std are over those k. Trajectory-level: max score over t < task_min_step.\n\n";
    if (which == QLatin1String("overall") || which == QLatin1String("all")) {
        s << "## Table 1: overall performance\n\n";
        QStringList header{QStringLiteral("Method")};
        std::vector<std::vector<Cell>> columns;
        for (const Entry &d : datasets) {
            for (const QString &key : {QStringLiteral("seen.trajectory_auroc"), QStringLiteral("unseen.trajectory_auroc"),
                                       QStringLiteral("seen.timestamp_auroc"), QStringLiteral("unseen.timestamp_auroc")}) {
                header << QStringLiteral("%1 %2 %3").arg(d.name, key.startsWith(QLatin1String("seen")) ? QStringLiteral("seen") : QStringLiteral("unseen"),
                                                        key.contains(QLatin1String("trajectory")) ? QStringLiteral("traj") : QStringLiteral("ts"));
                std::vector<Cell> c;
                for (const QString &m : overallMethods())
                    c.push_back(cellOf(d.methods.value(m).toObject(), key));
                columns.push_back(c);
            }
        }
        table(s, header, overallMethods(), columns, true);
    }
    if (which == QLatin1String("ablation") || which == QLatin1String("all")) {
        s << "## Table 2: ablation\n\n";
        for (const Entry &d : datasets) {
            s << "### " << d.name << "\n\n";
            std::vector<std::vector<Cell>> columns(6);
            for (const QString &m : ablationMethods()) {
                const QJsonObject o = d.methods.value(m).toObject();
                const Cell ts = cellOf(o, QStringLiteral("seen.trajectory_auroc")), tu = cellOf(o, QStringLiteral("unseen.trajectory_auroc"));
                const Cell ss = cellOf(o, QStringLiteral("seen.timestamp_auroc")), su = cellOf(o, QStringLiteral("unseen.timestamp_auroc"));
                columns[0].push_back(ts);
                columns[1].push_back(tu);
                columns[2].push_back(average(ts, tu));
                columns[3].push_back(ss);
                columns[4].push_back(su);
                columns[5].push_back(average(ss, su));
            }
            table(s, {QStringLiteral("Method"), QStringLiteral("Traj seen"), QStringLiteral("Traj unseen"), QStringLiteral("Traj avg"),
                      QStringLiteral("TS seen"), QStringLiteral("TS unseen"), QStringLiteral("TS avg")},
                  ablationMethods(), columns, false);
        }
    }
    if (which == QLatin1String("scaling") || which == QLatin1String("all")) {
        s << "## Data scaling: unseen timestamp AUROC of FailureSpot-MLP\n\nRows: fraction of each seen task's rollouts in "
             "the (weak pretraining) training split, 60 % being the main configuration; columns: timestamp-annotation budget "
             "(of the seen-task trajectories).\n\n";
        for (const Entry &d : datasets) {
            s << "### " << d.name << "\n\n| pretrain \\ budget | 0 % | 5 % | 10 % | 15 % | 20 % |\n|---|---:|---:|---:|---:|---:|\n";
            for (double p : {0.2, 0.4, 0.6, 0.8}) {
                s << "| " << int(p * 100) << " %";
                for (double b : {0.0, 0.05, 0.1, 0.15, 0.2}) {
                    const Cell c = cellOf(d.methods.value(QStringLiteral("FailureSpot-MLP p=%1 b=%2").arg(p).arg(b)).toObject(),
                                          QStringLiteral("unseen.timestamp_auroc"));
                    s << " | " << (c.notApplicable    ? QString::fromLatin1(kNotApplicableUnseen)
                                   : std::isnan(c.mean) ? QStringLiteral("--")
                                                        : QString::number(100 * c.mean, 'f', 1) + c.seedsSuffix());
                }
                s << " |\n";
            }
            s << "\n";
        }
    }
    return text;
}

} // namespace failurespot
