#include "command.h"

#include <cstdio>

namespace failurespot::cli {

const std::vector<Command> &commands()
{
    static const std::vector<Command> list = {
        {QStringLiteral("inspect"), QStringLiteral("describe a rollout file: policy, H, K, D, F, tasks, outcomes, lengths"), runInspect},
        {QStringLiteral("convert"), QStringLiteral("write any readable rollout data as a FailureSpot rollout file"), runConvert},
        {QStringLiteral("simulate"), QStringLiteral("simulate LIBERO-10-like VLA rollouts with injected failures and ground truth"), runSimulate},
        {QStringLiteral("signals"), QStringLiteral("weak-supervision signals and pseudo-labels per timestep, as CSV"), runSignals},
        {QStringLiteral("train"), QStringLiteral("train an MLP or LSTM failure detector (weak, timestamp, trajectory or cumulative labels)"), runTrain},
        {QStringLiteral("score"), QStringLiteral("score every timestep of a rollout file with a model, as CSV"), runScore},
        {QStringLiteral("contact-sheet"), QStringLiteral("PNG of frames from chosen trajectories, onsets outlined"), runContactSheet},
        {QStringLiteral("select"), QStringLiteral("rank unlabeled trajectories by the model's uncertainty for annotation"), runSelect},
        {QStringLiteral("band"), QStringLiteral("calibrate the functional conformal band and explain every value"), runBand},
        {QStringLiteral("metrics"), QStringLiteral("timestamp/trajectory AUROC and alarm metrics over the 15 alphas"), runMetrics},
        {QStringLiteral("experiment"), QStringLiteral("the paper's experiments: every baseline, tables, figures (resumable)"), runExperiment},
        {QStringLiteral("labels"), QStringLiteral("export, import (files or simulated ground truth) and agreement of the label database"), runLabels},
        {QStringLiteral("modes"), QStringLiteral("failure modes per policy and every detector's detection rate and delay per mode"), runModes},
        {QStringLiteral("realism"), QStringLiteral("statistics that tell whether trajectory labels suffice, side by side with real data"), runRealism},
    };
    return list;
}

QTextStream &out()
{
    static QTextStream stream(stdout);
    return stream;
}

QTextStream &err()
{
    static QTextStream stream(stderr);
    return stream;
}

int fail(const QString &command, const QString &message)
{
    out().flush();
    err() << "failurespot-cli " << command << ": " << message << Qt::endl;
    return Failed;
}

} // namespace failurespot::cli
