#include "scoretable.h"

#include "data/dataerror.h"

#include <QFile>
#include <QTextStream>

#include <cmath>

namespace failurespot {

namespace {

// Reads a small CSV without quoting (our own files never quote); returns header + rows.
std::vector<QStringList> readCsv(const QString &path, const QStringList &required, std::map<QString, int> &column)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot read: %1").arg(file.errorString()));
    QTextStream in(&file);
    const QStringList header = in.readLine().trimmed().split(u',');
    for (int i = 0; i < header.size(); ++i)
        column[header[i].trimmed()] = i;
    for (const QString &name : required)
        if (!column.count(name))
            throw DataError(path, QString(), name, QStringLiteral("missing column (the header needs %1)").arg(required.join(u',')));
    std::vector<QStringList> rows;
    while (!in.atEnd()) {
        const QString line = in.readLine();
        if (line.trimmed().isEmpty())
            continue;
        rows.push_back(line.split(u','));
        if (rows.back().size() < header.size())
            throw DataError(path, QStringLiteral("row %1").arg(rows.size() + 1), QString(),
                            QStringLiteral("%1 fields, the header has %2").arg(rows.back().size()).arg(header.size()));
    }
    return rows;
}

int optionalIndex(const QString &text, const QString &path, const QString &row, const QString &field)
{
    if (text.trimmed().isEmpty())
        return -1;
    bool ok = false;
    const int v = text.trimmed().toInt(&ok);
    if (!ok || v < 0)
        throw DataError(path, row, field, QStringLiteral("'%1' is not a timestamp index (use an empty field for none)").arg(text));
    return v;
}

} // namespace

std::map<QString, Eigen::VectorXf> readScoreTable(const QString &path)
{
    std::map<QString, int> column;
    const auto rows = readCsv(path, {QStringLiteral("trajectory"), QStringLiteral("t")}, column);
    // `score` when the file has it (what `score` and the experiment dumps write: the detector's
    // score, SAFE-MLP's s_t), else `p` (older files, whose p was the score).
    const QString field = column.count(QStringLiteral("score")) ? QStringLiteral("score") : QStringLiteral("p");
    if (!column.count(field))
        throw DataError(path, QString(), QStringLiteral("score"), QStringLiteral("missing column (the header needs trajectory,t,score or trajectory,t,p)"));
    std::map<QString, std::map<int, float>> collected;
    for (size_t r = 0; r < rows.size(); ++r) {
        const QStringList &cells = rows[r];
        const QString key = cells[column[QStringLiteral("trajectory")]].trimmed();
        const QString where = QStringLiteral("%1 (row %2)").arg(key).arg(r + 2);
        bool okT = false, okP = false;
        const int t = cells[column[QStringLiteral("t")]].toInt(&okT);
        const double p = cells[column[field]].toDouble(&okP);
        if (!okT || t < 0)
            throw DataError(path, where, QStringLiteral("t"), QStringLiteral("not a timestamp index"));
        if (!okP || !std::isfinite(p))
            throw DataError(path, where, field, QStringLiteral("'%1' is not a finite number").arg(cells[column[field]]));
        if (!collected[key].emplace(t, float(p)).second)
            throw DataError(path, where, QStringLiteral("t"), QStringLiteral("timestamp %1 appears twice").arg(t));
    }
    std::map<QString, Eigen::VectorXf> out;
    for (const auto &[key, steps] : collected) {
        Eigen::VectorXf v(Eigen::Index(steps.size()));
        int expected = 0;
        for (const auto &[t, p] : steps) {
            if (t != expected)
                throw DataError(path, key, QStringLiteral("t"), QStringLiteral("timestamps must run 0..T-1 without gaps; %1 is missing").arg(expected));
            v[expected++] = p;
        }
        out[key] = v;
    }
    return out;
}

void writeScoreTable(const QString &path, const std::map<QString, Eigen::VectorXf> &scores)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write: %1").arg(file.errorString()));
    QTextStream out(&file);
    out.setRealNumberPrecision(8);
    out << "trajectory,t,p\n";
    for (const auto &[key, p] : scores)
        for (Eigen::Index t = 0; t < p.size(); ++t)
            out << key << ',' << t << ',' << p[t] << '\n';
}

std::vector<LabelRow> readLabelTable(const QString &path)
{
    std::map<QString, int> column;
    const auto rows = readCsv(path, {QStringLiteral("trajectory"), QStringLiteral("task"), QStringLiteral("success"), QStringLiteral("t_dev"),
                                     QStringLiteral("t_rec")},
                              column);
    std::vector<LabelRow> out;
    for (size_t r = 0; r < rows.size(); ++r) {
        const QStringList &c = rows[r];
        LabelRow l;
        l.trajectory = c[column[QStringLiteral("trajectory")]].trimmed();
        const QString where = QStringLiteral("%1 (row %2)").arg(l.trajectory).arg(r + 2);
        bool ok = false;
        l.task = c[column[QStringLiteral("task")]].toInt(&ok);
        if (!ok)
            throw DataError(path, where, QStringLiteral("task"), QStringLiteral("not an integer task id"));
        const QString s = c[column[QStringLiteral("success")]].trimmed().toLower();
        if (s == QLatin1String("1") || s == QLatin1String("true"))
            l.success = true;
        else if (s == QLatin1String("0") || s == QLatin1String("false"))
            l.success = false;
        else
            throw DataError(path, where, QStringLiteral("success"), QStringLiteral("'%1' is not 0/1 or true/false").arg(s));
        l.tDev = optionalIndex(c[column[QStringLiteral("t_dev")]], path, where, QStringLiteral("t_dev"));
        l.tRec = optionalIndex(c[column[QStringLiteral("t_rec")]], path, where, QStringLiteral("t_rec"));
        if (l.tRec >= 0 && l.tRec <= l.tDev)
            throw DataError(path, where, QStringLiteral("t_rec"), QStringLiteral("t_rec = %1 must come after t_dev = %2").arg(l.tRec).arg(l.tDev));
        if (!l.success && l.tDev < 0)
            throw DataError(path, where, QStringLiteral("t_dev"), QStringLiteral("a failed trajectory needs its onset t_dev"));
        out.push_back(l);
    }
    return out;
}

QStringList readIdList(const QString &spec)
{
    if (!spec.startsWith(u'@'))
        return spec.split(u',', Qt::SkipEmptyParts);
    const QString path = spec.mid(1);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot read the id list: %1").arg(file.errorString()));
    QStringList ids;
    for (const QByteArray &line : file.readAll().split('\n'))
        if (!line.trimmed().isEmpty())
            ids << QString::fromUtf8(line.trimmed());
    return ids;
}

} // namespace failurespot

#include "model/trainingdata.h"

namespace failurespot {

std::vector<EvaluatedTrajectory> joinScoresAndLabels(const std::map<QString, Eigen::VectorXf> &scores,
                                                     const std::vector<LabelRow> &labels, const QString &scoresPath)
{
    std::vector<EvaluatedTrajectory> out;
    for (const LabelRow &l : labels) {
        const auto it = scores.find(l.trajectory);
        if (it == scores.end())
            throw DataError(scoresPath, l.trajectory, QStringLiteral("p"), QStringLiteral("no scores for this labeled trajectory"));
        EvaluatedTrajectory t;
        t.key = l.trajectory;
        t.task = l.task;
        t.failed = !l.success;
        t.tDev = l.tDev;
        t.scores = it->second;
        if (l.tDev >= t.scores.size())
            throw DataError(scoresPath, l.trajectory, QStringLiteral("t_dev"),
                            QStringLiteral("t_dev = %1 is beyond the %2 scored timestamps").arg(l.tDev).arg(t.scores.size()));
        t.labels = timestepLabels(int(t.scores.size()), t.failed, l.tDev, l.tRec);
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace failurespot
