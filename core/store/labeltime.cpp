#include "labeltime.h"

#include "countinglabel.h"
#include "labelstore.h"

namespace failurespot {

std::vector<LabelTime> labelTimes(const std::vector<Annotation> &annotations)
{
    std::vector<LabelTime> out;
    for (const Annotation &a : annotations)
        if (labelCounts(a))
            out.push_back({a.secondsSpent, a.timestepsWatched});
    return out;
}

std::vector<LabelTime> recordedLabelTimes(LabelStore &store, const QString &fingerprint)
{
    return labelTimes(store.annotations(fingerprint));
}

} // namespace failurespot
