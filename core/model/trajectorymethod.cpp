#include "trajectorymethod.h"

namespace failurespot {

QString recommendedTrajectoryMethod()
{
    // Issue 28's pre-registered rule (the highest mean leave-one-task-out AUROC inside the seen
    // tasks) picked TaskProject-MLP on the real pi0.5 RoboCasa hidden states: results.json's
    // "recommended_method" of that run, docs/results.md. It needs nothing of a new task.
    return QStringLiteral("TaskProject-MLP");
}

void TrajectoryMethod::configure(TrainingOptions &options) const
{
    options.taskNormalization = taskNormalization;
    options.taskProjection = taskProjection;
    options.balanceOutcomes = balanceOutcomes;
}

const std::vector<TrajectoryMethod> &trajectoryMethods()
{
    // SAFE trains its MLP for 1000 full-batch Adam steps; the experiments' 300 epochs of
    // 16-trajectory batches are about as many (ExperimentOptions::safeMlpEpochs), and SAFE-LSTM
    // keeps the experiments' 12.
    static const std::vector<TrajectoryMethod> methods = {
        // The experiment runner's candidate of the same name (core/experiment/transfertaskremoval),
        // trained the same way: the projection fitted on the training rollouts' early window, then
        // the outcome BCE head on the projected rows, z-scored.
        {recommendedTrajectoryMethod(),
         QStringLiteral("BCE of p_t against the outcome at every step, h_t with the task-predictive directions projected "
                        "out (INLP; nothing of a new task needed)"),
         LabelSource::Trajectory, DetectorKind::Mlp, std::nullopt, false, 30, true},
        {QStringLiteral("TaskNorm-SAFE-MLP"),
         QStringLiteral("SAFE-MLP's cumulative loss on h_t standardised by its own task's statistics (a new task's from its "
                        "unlabeled rollouts)"),
         LabelSource::Cumulative, DetectorKind::Mlp, TaskNormalization::Standardise, false, 300},
        {QStringLiteral("SAFE-MLP"), QStringLiteral("SAFE-MLP: cumulative loss on s_t, h_t z-scored with the pooled training statistics"),
         LabelSource::Cumulative, DetectorKind::Mlp, std::nullopt, false, 300},
        {QStringLiteral("SAFE-LSTM"), QStringLiteral("SAFE-LSTM: BCE of p_t against the outcome at every step, outcome weights"),
         LabelSource::Trajectory, DetectorKind::Lstm, std::nullopt, true, 12},
        // The experiment runner's task-normalised candidates of issue 28 (core/experiment/transfermethods),
        // as the product can train them: the outcome BCE head on h_t mapped by each task's statistics.
        {QStringLiteral("TaskNorm-MLP"), QStringLiteral("BCE of p_t against the outcome at every step, h_t standardised per task"),
         LabelSource::Trajectory, DetectorKind::Mlp, TaskNormalization::Standardise, false, 30},
        {QStringLiteral("TaskCentre-MLP"), QStringLiteral("BCE of p_t against the outcome at every step, h_t centred per task"),
         LabelSource::Trajectory, DetectorKind::Mlp, TaskNormalization::Centre, false, 30},
        {QStringLiteral("TaskWhiten-MLP"),
         QStringLiteral("BCE of p_t against the outcome at every step, h_t whitened per task (shrunk covariance)"),
         LabelSource::Trajectory, DetectorKind::Mlp, TaskNormalization::Whiten, false, 30},
        {QStringLiteral("trajectory-labels"),
         QStringLiteral("BCE of p_t against the outcome at every step, the head --model names (the experiments' "
                        "trajectory-label start)"),
         LabelSource::Trajectory, std::nullopt, std::nullopt, false, 30},
    };
    return methods;
}

std::optional<TrajectoryMethod> findTrajectoryMethod(const QString &name)
{
    for (const TrajectoryMethod &m : trajectoryMethods())
        if (m.name.compare(name, Qt::CaseInsensitive) == 0)
            return m;
    return std::nullopt;
}

} // namespace failurespot
