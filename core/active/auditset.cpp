#include "auditset.h"

#include "data/rolloutdataset.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

double auditDraw(const QString &fingerprint, const QString &key)
{
    // FNV-1a over "fingerprint\nkey", then the splitmix64 finaliser, as the store's agreement
    // overlap hashes a key: FNV-1a alone leaves similar keys ("demo_1", "demo_2") close in the
    // high bits, and the draw must look uniform for the audit set to be a random sample.
    quint64 h = 0xcbf29ce484222325ULL;
    const auto mix = [&h](const QByteArray &bytes) {
        for (const char c : bytes) {
            h ^= quint64(static_cast<unsigned char>(c));
            h *= 0x100000001b3ULL;
        }
    };
    mix(fingerprint.toUtf8());
    mix(QByteArrayLiteral("\n"));
    mix(key.toUtf8());
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    return double(h >> 11) * 0x1.0p-53;
}

AuditSet makeAuditSet(const RolloutDataset &dataset, const QString &fingerprint, double share)
{
    AuditSet a;
    a.share = std::clamp(share, 0.0, kMaximumAuditShare);
    a.isMember.assign(size_t(dataset.size()), 0);
    std::vector<std::pair<double, int>> drawn;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        const double u = auditDraw(fingerprint, t.key);
        if (u < a.share) {
            drawn.emplace_back(u, t.index);
            a.isMember[size_t(t.index)] = 1;
        } else {
            a.others.push_back(t.index);
        }
    }
    std::sort(drawn.begin(), drawn.end());
    for (const auto &[u, i] : drawn)
        a.members.push_back(i);
    std::sort(a.others.begin(), a.others.end());
    return a;
}

int auditPlaces(double share, int budget)
{
    if (share <= 0.0 || budget <= 0)
        return 0;
    const int places = int(std::lround(share * budget));
    return std::min(budget, std::max(budget >= 2 ? 1 : 0, places));
}

} // namespace failurespot
