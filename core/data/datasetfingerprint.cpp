#include "datasetfingerprint.h"

#include "rolloutcollection.h"

#include <QCryptographicHash>

namespace failurespot {

namespace {

// A few real values of the first usable trajectory in [begin, end), so two datasets with
// identical metadata but different content differ.
void addFirstFeatureRows(QCryptographicHash &hash, const RolloutDataset &dataset, int begin, int end)
{
    for (int i = begin; i < end; ++i) {
        const TrajectoryInfo &t = dataset.trajectory(i);
        if (!t.hasFeatures || !t.problems.isEmpty())
            continue;
        const TrajectoryData d = dataset.loadTrajectory(t.index);
        const Eigen::Index rows = std::min<Eigen::Index>(d.features.rows(), 4);
        hash.addData(QByteArrayView(reinterpret_cast<const char *>(d.features.data()), qsizetype(rows * d.features.cols() * sizeof(float))));
        return;
    }
}

} // namespace

QString datasetFingerprint(const RolloutDataset &dataset)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    const DatasetInfo &info = dataset.info();
    auto add = [&](const QString &text) { hash.addData((text + u'\x1f').toUtf8()); };
    add(info.format);
    add(info.policy);
    // Features derived from a plain file's observations (lowdimfeatures.h) are not the file's
    // own: they stay out, so label databases made before they existed still match the file.
    const bool derivedFeatures = !info.featureFields.isEmpty();
    add(QStringLiteral("%1 %2 %3 %4").arg(info.chunkSize).arg(info.execSteps).arg(info.actionDim)
            .arg(derivedFeatures ? 0 : info.featureDim));
    for (const TrajectoryInfo &t : dataset.trajectories())
        add(QStringLiteral("%1 %2 %3 %4 %5 %6 %7").arg(t.key).arg(t.numSamples).arg(t.numTimestamps).arg(t.taskId)
                .arg(t.hasSuccess ? int(t.success) : -1).arg(t.gtTDev).arg(t.gtTRec));
    if (derivedFeatures)
        return QString::fromLatin1(hash.result().toHex());
    // A collection samples every file, so replacing any one of them changes the fingerprint;
    // the path is left out, so a folder and a list of the same files match.
    if (const auto *collection = dynamic_cast<const RolloutCollection *>(&dataset)) {
        const std::vector<int> offsets = collection->memberOffsets();
        for (size_t m = 0; m + 1 < offsets.size(); ++m)
            addFirstFeatureRows(hash, dataset, offsets[m], offsets[m + 1]);
    } else {
        addFirstFeatureRows(hash, dataset, 0, dataset.size());
    }
    return QString::fromLatin1(hash.result().toHex());
}

} // namespace failurespot
