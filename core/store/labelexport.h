#pragma once

#include "labelstore.h"

#include <QByteArray>

#include <map>
#include <optional>
#include <vector>

namespace failurespot {

enum class LabelFormat { Csv, Json, LabelStudio, Elan };

// "csv", "json", "label-studio", "elan" (also "eaf").
std::optional<LabelFormat> parseLabelFormat(const QString &name);

// What one export covers: the annotations and, for the timeline formats, every trajectory of
// their datasets (lengths and tasks), in the store's order.
struct LabelSet
{
    QStringList datasets; // fingerprints
    std::map<QString, std::vector<TrajectoryRecord>> trajectories;
    std::vector<Annotation> annotations;
    FailureTaxonomy taxonomy; // the store's, so exports carry each mode's name next to its id

    const TrajectoryRecord *trajectory(const QString &dataset, const QString &key) const;
    // The trajectories of `dataset` in file order; none for a dataset the set does not hold.
    const std::vector<TrajectoryRecord> &trajectoriesOf(const QString &dataset) const;
};

// All datasets of the store, or only `fingerprint` when given. Throws StoreError(NotFound) for
// an unknown fingerprint.
LabelSet collectLabels(LabelStore &store, const QString &fingerprint = {});

// The JSON label document: {"format": "failurespot-labels", "version": 1, "annotations": [...]};
// each row with a failure mode also carries "failure_mode_name" from `taxonomy`.
QByteArray annotationsToJsonDocument(const std::vector<Annotation> &annotations, const FailureTaxonomy &taxonomy = {});
// An annotation's codec JSON plus "failure_mode_name" (the taxonomy's name; null without a mode).
QJsonObject annotationToExportJson(const Annotation &a, const FailureTaxonomy &taxonomy);

QByteArray exportLabels(const LabelSet &labels, LabelFormat format);
// Writes the export to `file`; throws StoreError(Io) naming the file.
void writeLabelFile(const LabelSet &labels, LabelFormat format, const QString &file);

// The failure segment of an annotation as inclusive timestamp indices [first, last]: from t_dev
// to t_rec - 1 (recovered) or T - 1 (failure). nullopt for no segment.
std::optional<std::pair<int, int>> failureSegment(const Annotation &a, int length);

} // namespace failurespot
