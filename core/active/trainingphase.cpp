#include "trainingphase.h"

namespace failurespot {

QString trainingPhaseId(TrainingPhase phase)
{
    switch (phase) {
    case TrainingPhase::Loading:
        return QStringLiteral("loading");
    case TrainingPhase::WeakPretraining:
        return QStringLiteral("weak pretraining");
    case TrainingPhase::TrajectoryLabels:
        return QStringLiteral("trajectory labels");
    case TrainingPhase::FineTuning:
        return QStringLiteral("fine-tuning");
    case TrainingPhase::Scoring:
        return QStringLiteral("scoring");
    case TrainingPhase::Assessing:
        return QStringLiteral("assessing");
    case TrainingPhase::RandomReference:
        return QStringLiteral("random reference");
    case TrainingPhase::Loaded:
        return QStringLiteral("loaded");
    }
    return {};
}

} // namespace failurespot
