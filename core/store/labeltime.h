#pragma once

#include "annotation.h"

#include <QString>

#include <vector>

namespace failurespot {

class LabelStore;

// What one label cost its annotator, as the store recorded it. The cost model's own record
// (RecordedCost, core/active/annotationcost.h) lives a layer above the store, which may not
// include it; callers in active/ and above copy these two fields across.
struct LabelTime
{
    double seconds = 0.0;      // Annotation::secondsSpent
    int timestepsWatched = 0;  // Annotation::timestepsWatched
};

// One record per label that counts (labelCounts, countinglabel.h), every annotator's: each is
// a measurement of how long labeling took, so a trajectory two annotators labeled gives two.
// Labels without a time (made before it was recorded, imported or simulated) are passed on
// as they are; the cost fit decides which records it can use.
std::vector<LabelTime> labelTimes(const std::vector<Annotation> &annotations);

// labelTimes of the dataset `fingerprint` in `store`, in the store's order (trajectory, then
// annotator). Throws StoreError like LabelStore::annotations.
std::vector<LabelTime> recordedLabelTimes(LabelStore &store, const QString &fingerprint);

} // namespace failurespot
