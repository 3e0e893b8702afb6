#include "rolloutcollection.h"

#include "dataerror.h"
#include "lerobotdataset.h"
#include "naturalorder.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <map>

namespace failurespot {

namespace {

QString baseName(const QString &path)
{
    return QFileInfo(path).completeBaseName();
}

// A member's own frames pass through the collection's cache; its cache would only hold copies.
constexpr int kMemberFrameCache = 1;

} // namespace

QStringList RolloutCollection::rolloutFilesIn(const QString &folder)
{
    const QDir dir(folder);
    QStringList files;
    for (const QString &name : dir.entryList({QStringLiteral("*.h5"), QStringLiteral("*.hdf5")}, QDir::Files))
        files << dir.filePath(name);
    sortNaturally(files);
    return files;
}

QStringList RolloutCollection::splitList(const QString &list)
{
    QStringList files;
    for (const QString &part : list.split(u','))
        if (!part.trimmed().isEmpty())
            files << part.trimmed();
    return files;
}

RolloutCollection::RolloutCollection(const QString &path, QStringList members, const QString &featureColumn)
{
    m_info.path = path;
    if (members.isEmpty())
        throw DataError(path, QString(), QString(), QStringLiteral("names no rollout files"));
    std::sort(members.begin(), members.end(), [](const QString &a, const QString &b) {
        const QString fa = QFileInfo(a).fileName(), fb = QFileInfo(b).fileName();
        return fa == fb ? naturalLess(a, b) : naturalLess(fa, fb);
    });
    std::map<QString, QString> byPrefix; // base name -> member, so keys stay unique
    for (const QString &file : members) {
        if (QFileInfo(file).isDir() && !LerobotDataset::canOpen(file))
            throw DataError(file, QString(), QString(),
                            QStringLiteral("is a folder: a list of rollout files names files (or open the folder alone)"));
        const QString prefix = baseName(file);
        if (const auto it = byPrefix.find(prefix); it != byPrefix.end())
            throw DataError(file, QString(), QString(),
                            QStringLiteral("has the base name '%1' of %2 too: the trajectory keys <file>/<key> would collide")
                                .arg(prefix, it->second));
        byPrefix[prefix] = file;
        m_members.push_back(openRolloutDataset(file, featureColumn));
        m_members.back()->setFrameCacheCapacity(kMemberFrameCache);
    }

    const DatasetInfo &first = m_members.front()->info();
    m_info = first;
    m_info.path = path;
    m_info.format = first.format + QStringLiteral(" collection");
    m_info.notes.clear();
    QStringList names;
    for (const auto &member : m_members)
        names << baseName(member->info().path);
    m_info.notes << QStringLiteral("%1 files as one dataset (%2); trajectory keys are <file>/<key>")
                        .arg(m_members.size()).arg(names.join(QStringLiteral(", ")));

    // A note every member makes is said once; one only some make names them.
    std::vector<std::pair<QString, QStringList>> notes;
    for (size_t m = 0; m < m_members.size(); ++m) {
        const RolloutDataset &member = *m_members[m];
        checkAgrees(member);
        addMember(member, int(m), names[int(m)]);
        for (const QString &note : member.info().notes) {
            auto it = std::find_if(notes.begin(), notes.end(), [&](const auto &n) { return n.first == note; });
            if (it == notes.end())
                notes.push_back({note, {names[int(m)]}});
            else
                it->second << names[int(m)];
        }
        for (const QString &camera : member.info().cameraNames)
            if (!m_info.cameraNames.contains(camera))
                m_info.cameraNames << camera;
    }
    for (const auto &[note, where] : notes)
        m_info.notes << (where.size() == names.size() ? note : QStringLiteral("%1 (in %2)").arg(note, where.join(QStringLiteral(", "))));
}

void RolloutCollection::checkAgrees(const RolloutDataset &member) const
{
    const DatasetInfo &a = m_members.front()->info();
    const DatasetInfo &b = member.info();
    auto differ = [&](const QString &field, const QString &what, const QString &here, const QString &there) {
        throw DataError(b.path, QString(), field,
                        QStringLiteral("%1 %2 here, but %3 in %4: the files of one dataset must agree")
                            .arg(what, here, there, QFileInfo(a.path).fileName()));
    };
    auto list = [](const QStringList &v) { return v.isEmpty() ? QStringLiteral("(none)") : v.join(QStringLiteral(", ")); };
    auto check = [&](const QString &field, const QString &what, const QString &symbol, int here, int there) {
        if (here != there)
            differ(field, what, QStringLiteral("%1 = %2").arg(symbol).arg(here), QStringLiteral("%1 = %2").arg(symbol).arg(there));
    };
    if (b.format != a.format)
        differ(QStringLiteral("/data@fs_format"), QStringLiteral("format"), b.format, a.format);
    if (b.policy != a.policy)
        differ(QStringLiteral("/data@policy"), QStringLiteral("policy"), b.policy, a.policy);
    check(QStringLiteral("/data@chunk_size"), QStringLiteral("chunk size"), QStringLiteral("H"), b.chunkSize, a.chunkSize);
    check(QStringLiteral("/data@exec_steps"), QStringLiteral("exec steps"), QStringLiteral("K"), b.execSteps, a.execSteps);
    check(QStringLiteral("actions"), QStringLiteral("action dim"), QStringLiteral("D"), b.actionDim, a.actionDim);
    check(QStringLiteral("vla/features"), QStringLiteral("feature dim"), QStringLiteral("F"), b.featureDim, a.featureDim);
    if (b.signalNames != a.signalNames)
        differ(QStringLiteral("vla/signals"), QStringLiteral("signals"), list(b.signalNames), list(a.signalNames));
    if (b.featureFields != a.featureFields || b.featureWidths != a.featureWidths)
        differ(QStringLiteral("features"), QStringLiteral("feature fields"), list(b.featureFields), list(a.featureFields));
}

void RolloutCollection::addMember(const RolloutDataset &member, int memberIndex, const QString &prefix)
{
    for (const TrajectoryInfo &local : member.trajectories()) {
        TrajectoryInfo t = local;
        t.index = size();
        t.key = prefix + u'/' + local.key;
        m_trajectories.push_back(std::move(t));
        m_source.emplace_back(memberIndex, local.index);
    }
}

std::vector<int> RolloutCollection::memberOffsets() const
{
    std::vector<int> offsets{0};
    for (const auto &member : m_members)
        offsets.push_back(offsets.back() + member->size());
    return offsets;
}

TrajectoryData RolloutCollection::loadTrajectory(int index) const
{
    trajectory(index); // range check, naming the collection
    const auto [m, local] = m_source[size_t(index)];
    return m_members[size_t(m)]->loadTrajectory(local);
}

cv::Mat RolloutCollection::readFrame(int index, int frameIndex) const
{
    return readCameraFrame(index, 0, frameIndex);
}

int RolloutCollection::readFrameCount(int index) const
{
    return readCameraFrameCount(index, 0);
}

cv::Mat RolloutCollection::readCameraFrame(int index, int camera, int frameIndex) const
{
    const auto [m, local] = m_source[size_t(index)];
    return m_members[size_t(m)]->frame(local, camera, frameIndex);
}

int RolloutCollection::readCameraFrameCount(int index, int camera) const
{
    const auto [m, local] = m_source[size_t(index)];
    return m_members[size_t(m)]->frameCount(local, camera);
}

} // namespace failurespot
