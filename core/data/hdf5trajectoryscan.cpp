#include "hdf5trajectoryscan.h"

#include "hdf5camerascan.h"
#include "hdf5groupscan.h"
#include "hdf5access.h"
#include "lowdimfeatures.h"
#include "rolloutformat.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <optional>

namespace failurespot {

using namespace hdf5;

namespace {

QString languageInstruction(const QString &problemInfo)
{
    // LIBERO keeps the instruction in the dataset-wide problem_info JSON.
    const QJsonDocument doc = QJsonDocument::fromJson(problemInfo.toUtf8());
    return doc.object().value(QStringLiteral("language_instruction")).toString();
}

// Every trajectory has the width the first one gave the dataset (`datasetWidth`, 0 until then);
// `what` names it as the problem does, "action width D".
void agreeOnWidth(Hdf5GroupScan &scan, const char *field, const QString &what, int width, int &datasetWidth)
{
    if (datasetWidth == 0)
        datasetWidth = width;
    else if (datasetWidth != width)
        scan.problem(QLatin1String(field), QStringLiteral("%1 = %2 differs from the dataset's %3 = %4")
                                               .arg(what)
                                               .arg(width)
                                               .arg(what.back())
                                               .arg(datasetWidth));
}

void scanActions(Hdf5GroupScan &scan, const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset)
{
    H5T_class_t typeClass{};
    if (auto shape = scan.shape(format::kActions, &typeClass)) {
        if (shape->size() != 2) {
            scan.problem(QLatin1String(format::kActions),
                         QStringLiteral("expected shape (N, D), found %1").arg(shapeText(*shape)));
            return;
        }
        if (typeClass != H5T_FLOAT) {
            scan.problem(QLatin1String(format::kActions),
                         QStringLiteral("wrong dtype: expected float32 or float64, found %1")
                             .arg(typeClassName(typeClass)));
            return;
        }
        t.numSamples = int((*shape)[0]);
        const int width = int((*shape)[1]);
        if (width == 0) {
            t.notes << QLatin1String(kZeroWidthActionsNote);
            return;
        }
        t.hasActions = true;
        agreeOnWidth(scan, format::kActions, QStringLiteral("action width D"), width, dataset.actionDim);
        return;
    }
    if (auto states = scan.shape(format::kStates)) {
        t.numSamples = states->empty() ? 0 : int((*states)[0]);
        t.notes << QStringLiteral("states only: this demo has no actions");
        return;
    }
    (void)group;
    t.notes << QStringLiteral("no actions");
}

void scanPolicyOutputs(Hdf5GroupScan &scan, TrajectoryInfo &t, DatasetInfo &dataset)
{
    H5T_class_t featureType{}, chunkType{}, stepType{};
    auto features = scan.shape(format::kFeatures, &featureType);
    auto chunks = scan.shape(format::kChunks, &chunkType);
    auto steps = scan.shape(format::kEnvStep, &stepType);
    std::optional<int> rows;
    auto agreeOnT = [&](const char *field, hsize_t value) {
        if (!rows) {
            rows = int(value);
        } else if (*rows != int(value)) {
            scan.problem(QLatin1String(field),
                         QStringLiteral("has T = %1 timestamps, but %2 has T = %3")
                             .arg(value)
                             .arg(features ? QLatin1String(format::kFeatures)
                                           : QLatin1String(format::kChunks))
                             .arg(*rows));
        }
    };
    if (features) {
        if (features->size() != 2) {
            scan.problem(QLatin1String(format::kFeatures),
                         QStringLiteral("expected shape (T, F), found %1").arg(shapeText(*features)));
        } else if (featureType != H5T_FLOAT) {
            scan.problem(QLatin1String(format::kFeatures),
                         QStringLiteral("wrong dtype: expected float32, found %1")
                             .arg(typeClassName(featureType)));
        } else {
            t.hasFeatures = true;
            agreeOnT(format::kFeatures, (*features)[0]);
            agreeOnWidth(scan, format::kFeatures, QStringLiteral("feature width F"), int((*features)[1]), dataset.featureDim);
        }
    }
    if (chunks) {
        const QString field = QLatin1String(format::kChunks);
        if (chunks->size() != 3) {
            scan.problem(field, QStringLiteral("expected shape (T, H, D), found %1").arg(shapeText(*chunks)));
        } else if (chunkType != H5T_FLOAT) {
            scan.problem(field, QStringLiteral("wrong dtype: expected float32, found %1")
                                    .arg(typeClassName(chunkType)));
        } else if (int((*chunks)[1]) != dataset.chunkSize) {
            scan.problem(field, QStringLiteral("chunk length %1 differs from /data@chunk_size H = %2")
                                    .arg((*chunks)[1])
                                    .arg(dataset.chunkSize));
        } else if (dataset.actionDim != 0 && int((*chunks)[2]) != dataset.actionDim) {
            scan.problem(field, QStringLiteral("chunk action width %1 differs from the actions' D = %2")
                                    .arg((*chunks)[2])
                                    .arg(dataset.actionDim));
        } else {
            t.hasChunks = true;
            if (dataset.actionDim == 0)
                dataset.actionDim = int((*chunks)[2]);
            agreeOnT(format::kChunks, (*chunks)[0]);
        }
    }
    if (steps) {
        const QString field = QLatin1String(format::kEnvStep);
        if (steps->size() != 1)
            scan.problem(field, QStringLiteral("expected shape (T,), found %1").arg(shapeText(*steps)));
        else if (stepType != H5T_INTEGER)
            scan.problem(field, QStringLiteral("wrong dtype: expected int32, found %1")
                                    .arg(typeClassName(stepType)));
        else
            agreeOnT(format::kEnvStep, (*steps)[0]);
    } else if (features || chunks) {
        scan.problem(QLatin1String(format::kEnvStep),
                     QStringLiteral("missing: vla/features and vla/action_chunks need the env step "
                                    "at which each chunk was queried"));
    }
    t.numTimestamps = rows.value_or(t.numSamples);
}

// Named signals must have one value per timestamp; the dataset's signal list is the set
// the first trajectory carries (the writer gives every trajectory the same set).
void scanSignals(Hdf5GroupScan &scan, const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset)
{
    if (!linkExists(group, QLatin1String(format::kSignals)))
        return;
    QStringList names = childDatasets(group.openGroup(format::kSignals));
    names.sort();
    for (const QString &name : names) {
        const std::string path = std::string(format::kSignals) + '/' + name.toStdString();
        H5T_class_t typeClass{};
        auto shape = scan.shape(path.c_str(), &typeClass);
        const QString field = QLatin1String(format::kSignals) + u'/' + name;
        if (!shape || shape->size() != 1 || int((*shape)[0]) != t.numTimestamps)
            scan.problem(field, QStringLiteral("expected shape (T,) with T = %1").arg(t.numTimestamps));
        else if (typeClass != H5T_FLOAT)
            scan.problem(field, QStringLiteral("wrong dtype: expected float32, found %1").arg(typeClassName(typeClass)));
    }
    if (t.index == 0)
        dataset.signalNames = names;
    else if (names != dataset.signalNames)
        scan.problem(QLatin1String(format::kSignals),
                     QStringLiteral("carries signals [%1], the dataset's first trajectory [%2]")
                         .arg(names.join(QStringLiteral(", ")), dataset.signalNames.join(QStringLiteral(", "))));
}

} // namespace

TrajectoryInfo scanTrajectoryGroup(const H5::Group &data, const QString &key, int index,
                                   bool native, DatasetInfo &dataset)
{
    TrajectoryInfo t;
    t.index = index;
    t.key = key;
    H5::Group group = data.openGroup(key.toStdString());
    Hdf5GroupScan scan(group, t, dataset);

    t.taskId = int(scan.integer(format::kTaskId).value_or(-1));
    t.task = scan.string(format::kTask).value_or(QString());
    if (t.task.isEmpty() && !dataset.problemInfo.isEmpty())
        t.task = languageInstruction(dataset.problemInfo);
    if (auto success = scan.integer(format::kSuccess)) {
        t.success = *success != 0;
        t.hasSuccess = true;
    }

    scanActions(scan, group, t, dataset);
    if (auto n = scan.integer(format::kNumSamples)) {
        if (t.numSamples == 0)
            t.numSamples = int(*n);
        else if (*n != t.numSamples)
            scan.problem(QLatin1String("@num_samples"),
                         QStringLiteral("says %1 env steps, but actions have %2 rows")
                             .arg(*n)
                             .arg(t.numSamples));
    }
    scanCameras(group, t, dataset);
    if (native) {
        scanPolicyOutputs(scan, t, dataset);
        scanSignals(scan, group, t, dataset);
    }
    else {
        t.numTimestamps = t.numSamples;
        scanLowDimFeatures(group, t, dataset);
    }

    t.gtMode = scan.string(format::kGtMode).value_or(QString());
    const auto dev = scan.integer(format::kGtTDev);
    const auto rec = scan.integer(format::kGtTRec);
    if (dev || rec) {
        t.hasGroundTruth = true;
        t.gtTDev = int(dev.value_or(-1));
        t.gtTRec = int(rec.value_or(-1));
        if (t.gtTDev < -1 || t.gtTDev >= t.numTimestamps)
            scan.problem(QLatin1String("@gt_t_dev"), QStringLiteral("%1 is outside [0, T = %2)")
                                                         .arg(t.gtTDev)
                                                         .arg(t.numTimestamps));
        if (t.gtTRec != -1 && (t.gtTDev == -1 || t.gtTRec <= t.gtTDev || t.gtTRec > t.numTimestamps))
            scan.problem(QLatin1String("@gt_t_rec"),
                         QStringLiteral("%1 must lie after gt_t_dev = %2 and within T = %3")
                             .arg(t.gtTRec)
                             .arg(t.gtTDev)
                             .arg(t.numTimestamps));
    }
    return t;
}

} // namespace failurespot
