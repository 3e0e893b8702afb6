#include "workassignment.h"

#include "store/countinglabel.h"

#include <QByteArray>

#include <algorithm>
#include <cstdlib>
#include <map>

namespace failurespot {

bool isFinished(AnnotationStatus status)
{
    return status == AnnotationStatus::Labeled || status == AnnotationStatus::NeedsReview;
}

bool inAgreementOverlap(const QString &trajectoryKey, double fraction)
{
    if (fraction <= 0.0)
        return false;
    quint64 h = 0xcbf29ce484222325ULL;
    for (const char c : trajectoryKey.toUtf8()) {
        h ^= quint64(static_cast<unsigned char>(c));
        h *= 0x100000001b3ULL;
    }
    // FNV-1a alone leaves similar keys ("traj-1", "traj-2") close in the high bits.
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    return double(h >> 11) * 0x1.0p-53 < fraction;
}

std::vector<ReviewItem> reviewOrder(const std::vector<Annotation> &annotations)
{
    std::vector<ReviewItem> items;
    std::map<QString, size_t> index;
    for (const Annotation &a : annotations) {
        auto [it, added] = index.try_emplace(a.trajectory, items.size());
        if (added)
            items.push_back(ReviewItem{a.trajectory, false, false, -1, {}});
        ReviewItem &item = items[it->second];
        item.needsReview = item.needsReview || a.status == AnnotationStatus::NeedsReview;
        if (labelCounts(a)) {
            for (const Annotation &other : item.labels) {
                if (!labelCounts(other))
                    continue;
                item.outcomeDiffers = item.outcomeDiffers || *other.outcome != *a.outcome;
                if (a.tDev >= 0 && other.tDev >= 0)
                    item.tDevGap = std::max(item.tDevGap, std::abs(a.tDev - other.tDev));
            }
        }
        item.labels.push_back(a);
    }
    std::vector<ReviewItem> queue;
    for (ReviewItem &item : items)
        if (item.needsReview || item.disagreement())
            queue.push_back(std::move(item));
    std::stable_sort(queue.begin(), queue.end(), [](const ReviewItem &a, const ReviewItem &b) {
        if (a.needsReview != b.needsReview)
            return a.needsReview;
        if (a.outcomeDiffers != b.outcomeDiffers)
            return a.outcomeDiffers;
        return a.tDevGap > b.tDevGap;
    });
    return queue;
}

} // namespace failurespot
