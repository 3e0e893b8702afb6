#pragma once

#include <QString>

namespace failurespot {

// What a round's training job is doing, and what a model came from. Compared as values; the
// stable id is what the label database's model versions and the model files record, and the
// workbench names phases for the annotator in ui/ (trainingPhaseName).
enum class TrainingPhase {
    Loading,          // the worker stacks the dataset's features (before trainRoundModel)
    WeakPretraining,  // the start model on the weak pseudo-labels
    TrajectoryLabels, // the start model on the recorded outcomes (no weak-supervision inputs)
    FineTuning,       // from the start model on the human labels
    Scoring,
    Assessing,
    RandomReference,  // random's expected curve for the Model tab
    Loaded,           // a saved version scored again, no training
};

// "loading", "weak pretraining", "trajectory labels", "fine-tuning", "scoring", "assessing",
// "random reference", "loaded": what the database and the model files have always held.
QString trainingPhaseId(TrainingPhase phase);

} // namespace failurespot
