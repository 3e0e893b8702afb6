#include "experimentmanifest.h"

#include "experiment/jsonfiles.h"
#include "data/dataerror.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace failurespot {

namespace {

const QString kManifestFile = QStringLiteral("experiment.json");

QString compact(const QJsonValue &v)
{
    if (v.isUndefined())
        return QStringLiteral("(absent)");
    if (v.isString())
        return v.toString();
    QJsonDocument doc = v.isArray() ? QJsonDocument(v.toArray()) : v.isObject() ? QJsonDocument(v.toObject()) : QJsonDocument();
    if (!doc.isNull())
        return QString::fromUtf8(doc.toJson(QJsonDocument::Compact));
    return QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact)).mid(1).chopped(1);
}

QJsonObject datasetsByName(const QJsonObject &manifest)
{
    QJsonObject byName;
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray()) {
        QJsonObject entry = d.toObject();
        for (const QString &field : manifestDatasetInformationalFields())
            entry.remove(field);
        byName.insert(entry.value(QStringLiteral("name")).toString(), entry);
    }
    return byName;
}

QStringList datasetNames(const QJsonObject &manifest)
{
    QStringList names;
    for (const QJsonValue &d : manifest.value(QStringLiteral("datasets")).toArray())
        names << d.toObject().value(QStringLiteral("name")).toString();
    return names;
}

// whereA, whereB: "in DIR" or "in the folder", "now".
void compareDatasets(const QJsonObject &a, const QJsonObject &b, const QString &whereA, const QString &whereB, bool sharedOnly,
                     QStringList &out)
{
    const QJsonObject da = datasetsByName(a), db = datasetsByName(b);
    if (!sharedOnly && datasetNames(a) != datasetNames(b))
        out << QStringLiteral("datasets: %1 %2, %3 %4")
                   .arg(datasetNames(a).join(QStringLiteral(", ")), whereA, datasetNames(b).join(QStringLiteral(", ")), whereB);
    for (auto d = da.begin(); d != da.end(); ++d) {
        if (!db.contains(d.key()))
            continue;
        const QJsonObject x = d.value().toObject(), y = db.value(d.key()).toObject();
        for (const QString &field : {QStringLiteral("fingerprint"), QStringLiteral("trajectories")})
            if (x.value(field) != y.value(field))
                out << QStringLiteral("dataset %1: %2 %3 %4, %5 %6")
                           .arg(d.key(), field, compact(x.value(field)), whereA, compact(y.value(field)), whereB);
    }
}

void compareOptions(const QJsonObject &a, const QJsonObject &b, const QString &whereA, const QString &whereB, QStringList &out)
{
    const QJsonObject oa = a.value(QStringLiteral("options")).toObject(), ob = b.value(QStringLiteral("options")).toObject();
    QStringList keys = oa.keys() + ob.keys();
    keys.removeDuplicates();
    keys.sort();
    for (const QString &k : keys)
        if (oa.value(k) != ob.value(k))
            out << QStringLiteral("options.%1: %2 %3, %4 %5").arg(k, compact(oa.value(k)), whereA, compact(ob.value(k)), whereB);
}

} // namespace

QJsonObject experimentOptionsJson(const ExperimentOptions &o)
{
    return QJsonObject{{QStringLiteral("budget_fraction"), o.budgetFraction}, {QStringLiteral("pretrain_fraction"), o.pretrainFraction},
                       {QStringLiteral("mlp_epochs"), o.mlpEpochs},           {QStringLiteral("safe_mlp_epochs"), o.safeMlpEpochs},
                       {QStringLiteral("lstm_epochs"), o.lstmEpochs},         {QStringLiteral("fine_tune_epochs"), o.fineTuneEpochs},
                       {QStringLiteral("hidden"), o.hidden},                  {QStringLiteral("actprobe_hidden"), o.actprobeHidden},
                       {QStringLiteral("learning_rate"), double(o.learningRate)}};
}

const QStringList &manifestInformationalFields()
{
    static const QStringList fields{QStringLiteral("threads_per_job"), QStringLiteral("written_by")};
    return fields;
}

const QStringList &manifestDatasetInformationalFields()
{
    static const QStringList fields{QStringLiteral("path")};
    return fields;
}

QStringList manifestDifferences(const QJsonObject &a, const QJsonObject &b, const QString &nameA, const QString &nameB)
{
    QStringList out;
    const QString whereA = QStringLiteral("in ") + nameA, whereB = QStringLiteral("in ") + nameB;
    compareDatasets(a, b, whereA, whereB, false, out);
    compareOptions(a, b, whereA, whereB, out);
    QStringList keys = a.keys() + b.keys();
    keys.removeDuplicates();
    keys.sort();
    for (const QString &k : keys) {
        if (k == QLatin1String("datasets") || k == QLatin1String("options") || manifestInformationalFields().contains(k))
            continue;
        if (a.value(k) != b.value(k))
            out << QStringLiteral("%1: %2 %3, %4 %5").arg(k, compact(a.value(k)), whereA, compact(b.value(k)), whereB);
    }
    return out;
}

QStringList cellCompatibilityDifferences(const QJsonObject &folder, const QJsonObject &plan)
{
    QStringList out;
    const QString kind = QStringLiteral("kind");
    if (folder.value(kind) != plan.value(kind))
        out << QStringLiteral("kind: %1 in the folder, %2 now").arg(compact(folder.value(kind)), compact(plan.value(kind)));
    compareDatasets(folder, plan, QStringLiteral("in the folder"), QStringLiteral("now"), true, out);
    compareOptions(folder, plan, QStringLiteral("in the folder"), QStringLiteral("now"), out);
    return out;
}

QJsonObject readManifest(const QString &dir)
{
    const QString path = QDir(dir).filePath(kManifestFile);
    QFile f(path);
    if (!f.exists())
        return {};
    if (!f.open(QIODevice::ReadOnly))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot read: %1").arg(f.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (!doc.isObject())
        throw DataError(path, QString(), QString(),
                        QStringLiteral("not an experiment manifest (%1)").arg(doc.isNull() ? error.errorString() : QStringLiteral("not an object")));
    return doc.object();
}

void claimExperimentFolder(const QString &dir, const QJsonObject &manifest)
{
    const QJsonObject existing = readManifest(dir);
    if (!existing.isEmpty()) {
        const QStringList differences = cellCompatibilityDifferences(existing, manifest);
        if (!differences.isEmpty())
            throw DataError(QDir(dir).filePath(kManifestFile), QString(), QString(),
                            QStringLiteral("this folder holds cells of another configuration (%1); use a new output folder")
                                .arg(differences.join(QStringLiteral("; "))));
    }
    writeJsonFile(QDir(dir).filePath(kManifestFile), manifest);
}

} // namespace failurespot
