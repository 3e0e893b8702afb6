#include "countinglabel.h"

namespace failurespot {

bool labelCounts(const Annotation &annotation)
{
    const bool finished = annotation.status == AnnotationStatus::Labeled || annotation.status == AnnotationStatus::NeedsReview;
    return finished && annotation.outcome.has_value();
}

bool preferLabel(const Annotation &candidate, const Annotation &current, const QString &viewer)
{
    if (!viewer.isEmpty()) {
        const bool candidateMine = candidate.annotator == viewer, currentMine = current.annotator == viewer;
        if (candidateMine != currentMine)
            return candidateMine;
    }
    if (candidate.updated != current.updated)
        return candidate.updated > current.updated;
    return candidate.id < current.id;
}

std::map<QString, Annotation> countingLabels(const std::vector<Annotation> &annotations, const QString &viewer)
{
    std::map<QString, Annotation> out;
    for (const Annotation &a : annotations) {
        if (!labelCounts(a))
            continue;
        auto it = out.find(a.trajectory);
        if (it == out.end())
            out.emplace(a.trajectory, a);
        else if (preferLabel(a, it->second, viewer))
            it->second = a;
    }
    return out;
}

} // namespace failurespot
