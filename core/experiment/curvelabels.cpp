#include "curvelabels.h"

#include "data/dataerror.h"
#include "data/datasetfingerprint.h"
#include "model/trainingdata.h"
#include "store/countinglabel.h"
#include "store/labelstore.h"
#include "store/storeerror.h"

#include <QCryptographicHash>
#include <QFileInfo>

#include <map>

namespace failurespot {

CurveLabels applyCurveLabels(const RolloutDataset &dataset, DatasetArrays &data, const QString &database)
{
    CurveLabels c;
    const int n = dataset.size();
    c.known.assign(size_t(n), 0);
    if (data.groundTruth.size() != data.features.rows.rows()) {
        // Some trajectories lack ground truth, so the loader kept none: rebuild it where it exists.
        data.groundTruth = Eigen::VectorXf::Zero(data.features.rows.rows());
        for (int i = 0; i < n; ++i) {
            const TrajectoryInfo &t = dataset.trajectory(i);
            if (t.hasGroundTruth)
                data.groundTruth.segment(data.features.offsets[size_t(i)], data.rows(i)) =
                    timestepLabels(data.rows(i), data.failed[size_t(i)], t.gtTDev, t.gtTRec);
        }
    }
    for (int i = 0; i < n; ++i)
        c.known[size_t(i)] = dataset.trajectory(i).hasGroundTruth;
    std::map<QString, Annotation> newest; // trajectory key -> its counting label (countinglabel.h)
    if (!database.isEmpty()) {
        if (!database.contains(QLatin1String("://")) && !QFileInfo::exists(database))
            throw DataError(database, QString(), QStringLiteral("--labels"), QStringLiteral("no such label database"));
        try {
            LabelStore store(database);
            newest = countingLabels(store.annotations(datasetFingerprint(dataset)));
        } catch (const StoreError &e) {
            throw DataError(database, QString(), QStringLiteral("--labels"), e.text());
        }
    }
    QCryptographicHash digest(QCryptographicHash::Sha256);
    for (int i = 0; i < n; ++i) {
        const TrajectoryInfo &t = dataset.trajectory(i);
        const auto it = newest.find(t.key);
        if (it != newest.end()) {
            const Annotation &a = it->second;
            const bool failed = *a.outcome == Outcome::Failure;
            const int tDev = *a.outcome == Outcome::CleanSuccess ? -1 : a.tDev;
            const int tRec = *a.outcome == Outcome::Recovered ? a.tRec : -1;
            data.failed[size_t(i)] = failed;
            data.tDev[size_t(i)] = tDev;
            data.groundTruth.segment(data.features.offsets[size_t(i)], data.rows(i)) = timestepLabels(data.rows(i), failed, tDev, tRec);
            c.known[size_t(i)] = 1;
            ++c.fromDatabase;
            digest.addData(QStringLiteral("%1:%2:%3:%4;").arg(t.key).arg(int(failed)).arg(tDev).arg(tRec).toUtf8());
        }
    }
    int known = 0;
    for (char k : c.known)
        known += k;
    if (known == 0)
        throw DataError(dataset.info().path, QString(), QStringLiteral("gt_t_dev"),
                        database.isEmpty()
                            ? QStringLiteral("learning curves reveal per-timestep ground truth (gt_t_dev, gt_t_rec) as the "
                                             "annotator's labels, and no trajectory has any; give a label database (--labels)")
                            : QStringLiteral("neither ground truth nor a finished label in %1 for any trajectory").arg(database));
    data.hasTimestampLabels = true; // for the known trajectories, which are the only ones used
    const int truth = known - c.fromDatabase;
    c.source = c.fromDatabase == 0 ? QStringLiteral("ground truth")
               : truth == 0        ? QStringLiteral("%1: %2 labels").arg(database).arg(c.fromDatabase)
                                   : QStringLiteral("%1: %2 labels, ground truth for %3 more").arg(database).arg(c.fromDatabase).arg(truth);
    c.digest = c.fromDatabase == 0 ? QString() : QString::fromLatin1(digest.result().toHex().left(16));
    return c;
}

CurveLabels outcomeCurveLabels(const RolloutDataset &dataset, DatasetArrays &data)
{
    CurveLabels c;
    const int n = dataset.size();
    c.known.assign(size_t(n), 0);
    data.groundTruth = Eigen::VectorXf::Zero(data.features.rows.rows());
    int known = 0;
    for (int i = 0; i < n; ++i) {
        if (!dataset.trajectory(i).hasSuccess)
            continue;
        data.groundTruth.segment(data.features.offsets[size_t(i)], data.rows(i)).setConstant(float(data.failed[size_t(i)]));
        c.known[size_t(i)] = 1;
        ++known;
    }
    if (known == 0)
        throw DataError(dataset.info().path, QString(), QStringLiteral("success"),
                        QStringLiteral("revealing outcomes needs trajectories with a recorded outcome, and none has one"));
    data.hasTimestampLabels = false;
    c.source = QStringLiteral("trajectory outcomes (every step labeled with the outcome)");
    c.digest = QStringLiteral("outcomes");
    return c;
}

} // namespace failurespot
