#include "labelexport.h"

#include "annotationcodec.h"
#include "elanformat.h"
#include "labelcsv.h"
#include "labelstudioformat.h"
#include "storeerror.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace failurespot {

std::optional<LabelFormat> parseLabelFormat(const QString &name)
{
    const QString n = name.toLower();
    if (n == QLatin1String("csv"))
        return LabelFormat::Csv;
    if (n == QLatin1String("json"))
        return LabelFormat::Json;
    if (n == QLatin1String("label-studio") || n == QLatin1String("labelstudio"))
        return LabelFormat::LabelStudio;
    if (n == QLatin1String("elan") || n == QLatin1String("eaf"))
        return LabelFormat::Elan;
    return std::nullopt;
}

const TrajectoryRecord *LabelSet::trajectory(const QString &dataset, const QString &key) const
{
    for (const TrajectoryRecord &t : trajectoriesOf(dataset))
        if (t.key == key)
            return &t;
    return nullptr;
}

const std::vector<TrajectoryRecord> &LabelSet::trajectoriesOf(const QString &dataset) const
{
    static const std::vector<TrajectoryRecord> none;
    const auto found = trajectories.find(dataset);
    return found == trajectories.end() ? none : found->second;
}

LabelSet collectLabels(LabelStore &store, const QString &fingerprint)
{
    LabelSet set;
    const QStringList known = store.datasets();
    if (!fingerprint.isEmpty() && !known.contains(fingerprint))
        throw StoreError(StoreError::NotFound, store.path(), QString(), QStringLiteral("dataset"),
                         QStringLiteral("no dataset with fingerprint %1 in this database").arg(fingerprint));
    set.datasets = fingerprint.isEmpty() ? known : QStringList{fingerprint};
    set.taxonomy = store.taxonomy();
    for (const QString &d : set.datasets) {
        set.trajectories[d] = store.trajectories(d);
        for (Annotation &a : store.annotations(d))
            set.annotations.push_back(std::move(a));
    }
    return set;
}

QJsonObject annotationToExportJson(const Annotation &a, const FailureTaxonomy &taxonomy)
{
    QJsonObject o = annotationToJson(a);
    // A mode the taxonomy does not know (an empty one: no store) is named by its id.
    o.insert(QStringLiteral("failure_mode_name"), a.failureMode.isEmpty() ? QJsonValue() : QJsonValue(taxonomy.displayName(a.failureMode)));
    return o;
}

QByteArray annotationsToJsonDocument(const std::vector<Annotation> &annotations, const FailureTaxonomy &taxonomy)
{
    QJsonArray rows;
    for (const Annotation &a : annotations)
        rows.append(annotationToExportJson(a, taxonomy));
    const QJsonObject document{{QStringLiteral("format"), QStringLiteral("failurespot-labels")},
                               {QStringLiteral("version"), 1},
                               {QStringLiteral("annotations"), rows}};
    return QJsonDocument(document).toJson(QJsonDocument::Indented);
}

QByteArray exportLabels(const LabelSet &labels, LabelFormat format)
{
    switch (format) {
    case LabelFormat::Csv:
        return annotationsToCsv(labels.annotations, labels.taxonomy);
    case LabelFormat::Json:
        return annotationsToJsonDocument(labels.annotations, labels.taxonomy);
    case LabelFormat::LabelStudio:
        return labelStudioTasks(labels);
    case LabelFormat::Elan:
        return elanDocument(labels);
    }
    return {};
}

void writeLabelFile(const LabelSet &labels, LabelFormat format, const QString &file)
{
    const QByteArray bytes = exportLabels(labels, format);
    // QSaveFile: a failed export never leaves a half-written file in place of a good one.
    QSaveFile out(file);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
        throw StoreError(StoreError::Io, file, QString(), QString(), QStringLiteral("cannot write: %1").arg(out.errorString()));
}

std::optional<std::pair<int, int>> failureSegment(const Annotation &a, int length)
{
    if (!a.outcome || a.tDev < 0 || a.tDev >= length)
        return std::nullopt;
    if (*a.outcome == Outcome::Failure)
        return std::make_pair(a.tDev, length - 1);
    if (*a.outcome == Outcome::Recovered) {
        const int last = a.tRec > a.tDev ? std::min(a.tRec, length) - 1 : length - 1;
        return std::make_pair(a.tDev, last);
    }
    return std::nullopt;
}

} // namespace failurespot
