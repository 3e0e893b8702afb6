#include "datasetfingerprint.h"

#include <QCryptographicHash>

namespace failurespot {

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
    // A few real values, so two files with identical metadata but different content differ.
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (derivedFeatures || !t.hasFeatures || !t.problems.isEmpty())
            continue;
        const TrajectoryData d = dataset.loadTrajectory(t.index);
        const Eigen::Index rows = std::min<Eigen::Index>(d.features.rows(), 4);
        hash.addData(QByteArrayView(reinterpret_cast<const char *>(d.features.data()), qsizetype(rows * d.features.cols() * sizeof(float))));
        break;
    }
    return QString::fromLatin1(hash.result().toHex());
}

} // namespace failurespot
