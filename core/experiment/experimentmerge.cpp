#include "experimentmerge.h"

#include "experiment/experimentcells.h"
#include "experiment/experimentmanifest.h"
#include "experiment/experimentrunner.h"
#include "experiment/jsonfiles.h"
#include "experiment/learningcurverunner.h"

#include "data/dataerror.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>

#include <map>

namespace failurespot {

namespace {

struct CellRef
{
    QString id;
    QString dataset, method; // tables only
    int seed = 0;
    QString scores;          // tables only: the scores CSV's path under the folder
};

std::vector<CellRef> expectedCells(const QJsonObject &manifest)
{
    std::vector<CellRef> refs;
    if (manifest.value(QStringLiteral("kind")).toString() == QLatin1String("learning-curve")) {
        for (const QString &id : learningCurveCellIds(manifest))
            refs.push_back({id, {}, {}, 0, {}});
        return refs;
    }
    const int seeds = manifest.value(QStringLiteral("seeds")).toInt();
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray())
        for (int seed = 0; seed < seeds; ++seed)
            for (const QJsonValue &m : manifest.value(QStringLiteral("methods")).toArray()) {
                const TableCell cell{d.toObject().value(QStringLiteral("name")).toString(), m.toString(), seed};
                refs.push_back({cell.id(), cell.dataset, cell.method, seed,
                                QStringLiteral("scores/%1/%2/seed%3.csv").arg(cell.dataset, methodSlug(cell.method)).arg(seed)});
            }
    return refs;
}

QString datasetDigest(const QJsonObject &manifest, const QString &cellId)
{
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray())
        if (cellId.startsWith(d.toObject().value(QStringLiteral("name")).toString() + QStringLiteral("/learning-curve/")))
            return d.toObject().value(QStringLiteral("labels_digest")).toString();
    return {};
}

void copyInto(const QString &from, const QString &to)
{
    if (QFileInfo(from).canonicalFilePath() == QFileInfo(to).canonicalFilePath() && QFileInfo::exists(to))
        return;
    QDir().mkpath(QFileInfo(to).absolutePath());
    QFile source(from);
    if (!source.open(QIODevice::ReadOnly))
        throw DataError(from, QString(), QString(), QStringLiteral("cannot read: %1").arg(source.errorString()));
    QSaveFile target(to); // a temporary file renamed into place, as every cell is written
    if (!target.open(QIODevice::WriteOnly) || target.write(source.readAll()) < 0 || !target.commit())
        throw DataError(to, QString(), QString(), QStringLiteral("cannot write: %1").arg(target.errorString()));
}

} // namespace

MergeReport mergeExperiments(const QStringList &dirs, const QString &outputDir)
{
    if (dirs.isEmpty())
        throw DataError(outputDir, QString(), QString(), QStringLiteral("merge needs at least one experiment folder"));
    QJsonObject manifest;
    for (const QString &dir : dirs) {
        if (!QFileInfo(dir).isDir())
            throw DataError(dir, QString(), QString(), QStringLiteral("no such experiment folder"));
        const QJsonObject m = readManifest(dir);
        if (m.isEmpty())
            throw DataError(QDir(dir).filePath(QStringLiteral("experiment.json")), QString(), QString(),
                            QStringLiteral("no experiment manifest: this folder was not written by `experiment` (or by a version "
                                           "before shards); rerun the experiment into it to record one"));
        if (manifest.isEmpty()) {
            manifest = m;
            continue;
        }
        const QStringList differences = manifestDifferences(manifest, m, dirs.first(), dir);
        if (!differences.isEmpty())
            throw DataError(dir, QString(), QString(),
                            QStringLiteral("cannot merge experiments of different configurations: %1").arg(differences.join(QStringLiteral("; "))));
    }
    QDir out(QFileInfo(outputDir).absoluteFilePath());
    if (!out.mkpath(QStringLiteral(".")))
        throw DataError(outputDir, QString(), QString(), QStringLiteral("cannot create the output folder"));
    const QJsonObject existing = readManifest(out.path());
    if (!existing.isEmpty() && !dirs.contains(outputDir)) {
        const QStringList differences = manifestDifferences(manifest, existing, dirs.first(), outputDir);
        if (!differences.isEmpty())
            throw DataError(outputDir, QString(), QString(),
                            QStringLiteral("the output folder holds another experiment: %1").arg(differences.join(QStringLiteral("; "))));
    }

    MergeReport report;
    report.kind = manifest.value(QStringLiteral("kind")).toString();
    const bool curves = report.kind == QLatin1String("learning-curve");
    const std::vector<CellRef> refs = expectedCells(manifest);
    report.cells = int(refs.size());
    std::map<QString, QJsonObject> cells;
    for (const CellRef &ref : refs) {
        for (const QString &dir : dirs) {
            const QString path = QDir(dir).filePath(QStringLiteral("cells/%1.json").arg(ref.id));
            const StoredCell found = curves ? readCurveCell(path, {}, manifest.value(QStringLiteral("warm_start")).toBool(),
                                                            datasetDigest(manifest, ref.id),
                                                            manifest.value(QStringLiteral("audit_share")).toDouble(0.0))
                                            : readTableCell(path);
            if (found.state == CellState::Corrupt)
                report.corrupt << QStringLiteral("%1: %2").arg(path, found.problem);
            if (found.state != CellState::Finished)
                continue;
            cells[ref.id] = found.cell;
            const QString target = out.filePath(QStringLiteral("cells/%1.json").arg(ref.id));
            if (QFileInfo(path).absoluteFilePath() != QFileInfo(target).absoluteFilePath()) {
                copyInto(path, target);
                if (!ref.scores.isEmpty() && QFileInfo::exists(QDir(dir).filePath(ref.scores)))
                    copyInto(QDir(dir).filePath(ref.scores), out.filePath(ref.scores));
                ++report.copied;
            }
            break;
        }
        if (!cells.count(ref.id))
            report.missing << ref.id;
    }
    writeJsonFile(out.filePath(QStringLiteral("experiment.json")), manifest);
    if (!report.missing.isEmpty())
        return report;
    if (curves) {
        report.results = writeLearningCurveResults(out, manifest, cells);
        return report;
    }
    QJsonObject cellsByDataset;
    QJsonArray order;
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray())
        order.append(d.toObject().value(QStringLiteral("name")));
    for (const CellRef &ref : refs) {
        QJsonObject byMethod = cellsByDataset.value(ref.dataset).toObject();
        QJsonObject bySeed = byMethod.value(ref.method).toObject();
        bySeed.insert(QString::number(ref.seed), cells.at(ref.id));
        byMethod.insert(ref.method, bySeed);
        cellsByDataset.insert(ref.dataset, byMethod);
    }
    report.results = writeExperimentResults(out, cellsByDataset, order, manifest.value(QStringLiteral("seeds")).toInt(),
                                            manifest.value(QStringLiteral("table")).toString());
    return report;
}

} // namespace failurespot
