#include "trainingphase.h"

#include <iterator>

namespace failurespot {

QString trainingPhaseId(TrainingPhase phase)
{
    // In the enum's order. The label database and the model files hold these: they never change.
    static constexpr const char *kIds[] = {"loading", "weak pretraining", "trajectory labels", "fine-tuning",
                                           "scoring", "assessing",        "random reference",  "loaded"};
    static_assert(std::size(kIds) == size_t(TrainingPhase::Loaded) + 1, "one id per phase");
    return QString::fromLatin1(kIds[size_t(phase)]);
}

} // namespace failurespot
