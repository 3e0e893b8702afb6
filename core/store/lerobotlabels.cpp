#include "lerobotlabels.h"

#include "store/countinglabel.h"
#include "store/storeerror.h"

#include "data/lerobotdataset.h"
#include "data/rolloutcollection.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

namespace failurespot {

namespace {

// Where trajectory `index` of `dataset` lives: the LeRobot dataset, its index there and, for a
// collection, the member's folder name.
struct EpisodeSource
{
    const LerobotDataset *lerobot = nullptr;
    int index = -1;
    QString member;
};

EpisodeSource sourceOf(const RolloutDataset &dataset, int index)
{
    if (const auto *lerobot = dynamic_cast<const LerobotDataset *>(&dataset))
        return {lerobot, index, QString()};
    if (const auto *collection = dynamic_cast<const RolloutCollection *>(&dataset)) {
        const std::vector<int> offsets = collection->memberOffsets();
        for (int m = 0; m < collection->memberCount(); ++m) {
            if (index >= offsets[size_t(m)] && index < offsets[size_t(m) + 1]) {
                const RolloutDataset &member = collection->member(m);
                return {dynamic_cast<const LerobotDataset *>(&member), index - offsets[size_t(m)],
                        QFileInfo(member.info().path).fileName()};
            }
        }
    }
    return {};
}

QJsonValue frameOrNull(int frame)
{
    return frame >= 0 ? QJsonValue(frame) : QJsonValue();
}

QJsonValue secondsOrNull(int frame, double fps)
{
    return frame >= 0 ? QJsonValue(frame / fps) : QJsonValue();
}

} // namespace

QByteArray lerobotLabelLines(const LabelSet &labels, const RolloutDataset &dataset, const QString &fingerprint)
{
    std::vector<Annotation> own;
    for (const Annotation &a : labels.annotations)
        if (a.dataset == fingerprint)
            own.push_back(a);
    const std::map<QString, Annotation> counting = countingLabels(own);
    QByteArray out;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        const EpisodeSource source = sourceOf(dataset, t.index);
        if (!source.lerobot)
            throw StoreError(StoreError::Validation, dataset.info().path, t.key, QStringLiteral("--format lerobot"),
                             QStringLiteral("is not a LeRobot dataset (meta/info.json): export it as csv or json"));
        const auto label = counting.find(t.key);
        if (label == counting.end())
            continue;
        const Annotation &a = label->second;
        const double fps = source.lerobot->meta().fps;
        const int episode = source.lerobot->meta().episodes[size_t(source.index)].index;
        QJsonObject line{{QStringLiteral("episode_index"), episode},
                         {QStringLiteral("outcome"), a.outcome ? QJsonValue(outcomeName(*a.outcome)) : QJsonValue()},
                         {QStringLiteral("t_dev_frame_index"), frameOrNull(a.tDev)},
                         {QStringLiteral("t_dev_timestamp"), secondsOrNull(a.tDev, fps)},
                         {QStringLiteral("t_rec_frame_index"), frameOrNull(a.tRec)},
                         {QStringLiteral("t_rec_timestamp"), secondsOrNull(a.tRec, fps)},
                         {QStringLiteral("failure_mode"), a.failureMode.isEmpty() ? QJsonValue() : QJsonValue(a.failureMode)},
                         {QStringLiteral("failure_mode_name"),
                          a.failureMode.isEmpty() ? QJsonValue() : QJsonValue(labels.taxonomy.displayName(a.failureMode))},
                         {QStringLiteral("annotator"), a.annotator},
                         {QStringLiteral("status"), statusName(a.status)}};
        if (!source.member.isEmpty())
            line.insert(QStringLiteral("dataset"), source.member);
        out += QJsonDocument(line).toJson(QJsonDocument::Compact) + '\n';
    }
    return out;
}

} // namespace failurespot
