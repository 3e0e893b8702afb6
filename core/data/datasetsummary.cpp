#include "datasetsummary.h"

#include <QJsonArray>
#include <QTextStream>

#include <algorithm>
#include <map>
#include <numeric>

namespace failurespot {

namespace {

DatasetSummary::LengthStats lengthStats(std::vector<int> values)
{
    DatasetSummary::LengthStats stats;
    if (values.empty())
        return stats;
    std::sort(values.begin(), values.end());
    stats.min = values.front();
    stats.max = values.back();
    stats.median = values[values.size() / 2];
    stats.mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    return stats;
}

QString cameraText(const CameraInfo &c)
{
    if (c.source == FrameSource::ExternalVideo)
        return c.name + QStringLiteral(" (video)");
    return QStringLiteral("%1 %2x%3").arg(c.name).arg(c.width).arg(c.height);
}

QString frameText(const TrajectoryInfo &t)
{
    if (t.cameras.size() > 1) {
        QStringList parts;
        for (const CameraInfo &c : t.cameras)
            parts << cameraText(c);
        return QStringLiteral("cameras ") + parts.join(QStringLiteral(", "));
    }
    switch (t.frameSource) {
    case FrameSource::InFile:
        return QStringLiteral("frames %1x%2 in file").arg(t.frameWidth).arg(t.frameHeight);
    case FrameSource::ExternalVideo:
        return QStringLiteral("video");
    case FrameSource::None:
        break;
    }
    return QStringLiteral("no frames");
}

QJsonObject lengthJson(const DatasetSummary::LengthStats &s)
{
    return QJsonObject{{QStringLiteral("min"), s.min},
                       {QStringLiteral("median"), s.median},
                       {QStringLiteral("mean"), s.mean},
                       {QStringLiteral("max"), s.max}};
}

} // namespace

DatasetSummary summarize(const RolloutDataset &dataset)
{
    DatasetSummary s;
    s.info = dataset.info();
    s.trajectories = dataset.size();
    std::vector<int> envSteps, timestamps;
    std::map<int, DatasetSummary::TaskRow> tasks;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        s.withOutcome += t.hasSuccess;
        s.successes += t.hasSuccess && t.success;
        s.withFeatures += t.hasFeatures;
        s.withChunks += t.hasChunks;
        s.withActions += t.hasActions;
        s.withFramesInFile += t.frameSource == FrameSource::InFile;
        s.withVideo += t.frameSource == FrameSource::ExternalVideo;
        s.withGroundTruth += t.hasGroundTruth;
        s.withProblems += !t.problems.isEmpty();
        envSteps.push_back(t.numSamples);
        timestamps.push_back(t.numTimestamps);
        DatasetSummary::TaskRow &row = tasks[t.taskId];
        row.taskId = t.taskId;
        if (row.task.isEmpty())
            row.task = t.task;
        ++row.trajectories;
        row.successes += t.hasSuccess && t.success;
    }
    s.envSteps = lengthStats(envSteps);
    s.timestamps = lengthStats(timestamps);
    for (auto &[id, row] : tasks)
        s.tasks.push_back(row);
    return s;
}

QJsonObject summaryToJson(const DatasetSummary &s, const RolloutDataset &dataset)
{
    QJsonArray tasks;
    for (const auto &row : s.tasks)
        tasks.append(QJsonObject{{QStringLiteral("task_id"), row.taskId},
                                 {QStringLiteral("task"), row.task},
                                 {QStringLiteral("trajectories"), row.trajectories},
                                 {QStringLiteral("successes"), row.successes}});
    QJsonArray trajectories;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        QJsonObject o{{QStringLiteral("key"), t.key},
                      {QStringLiteral("task_id"), t.taskId},
                      {QStringLiteral("N"), t.numSamples},
                      {QStringLiteral("T"), t.numTimestamps},
                      {QStringLiteral("features"), t.hasFeatures},
                      {QStringLiteral("chunks"), t.hasChunks},
                      {QStringLiteral("actions"), t.hasActions},
                      {QStringLiteral("frames"), t.frameSource == FrameSource::InFile},
                      {QStringLiteral("video"), t.frameSource == FrameSource::ExternalVideo}};
        QJsonArray cameras;
        for (const CameraInfo &c : t.cameras) {
            QJsonObject camera{{QStringLiteral("name"), c.name},
                               {QStringLiteral("source"), c.source == FrameSource::ExternalVideo
                                                              ? QStringLiteral("video") : QStringLiteral("file")},
                               {QStringLiteral("location"), c.location}};
            if (c.width > 0)
                camera.insert(QStringLiteral("width"), c.width);
            if (c.height > 0)
                camera.insert(QStringLiteral("height"), c.height);
            cameras.append(camera);
        }
        o.insert(QStringLiteral("cameras"), cameras);
        o.insert(QStringLiteral("success"), t.hasSuccess ? QJsonValue(t.success) : QJsonValue());
        if (t.hasGroundTruth) {
            o.insert(QStringLiteral("gt_t_dev"), t.gtTDev < 0 ? QJsonValue() : QJsonValue(t.gtTDev));
            o.insert(QStringLiteral("gt_t_rec"), t.gtTRec < 0 ? QJsonValue() : QJsonValue(t.gtTRec));
            if (!t.gtMode.isEmpty())
                o.insert(QStringLiteral("gt_mode"), t.gtMode);
        }
        if (!t.problems.isEmpty())
            o.insert(QStringLiteral("problems"), QJsonArray::fromStringList(t.problems));
        if (!t.notes.isEmpty())
            o.insert(QStringLiteral("notes"), QJsonArray::fromStringList(t.notes));
        trajectories.append(o);
    }
    const DatasetInfo &i = s.info;
    return QJsonObject{
        {QStringLiteral("file"), i.path},
        {QStringLiteral("format"), i.format},
        {QStringLiteral("policy"), i.policy},
        {QStringLiteral("H"), i.chunkSize},
        {QStringLiteral("K"), i.execSteps},
        {QStringLiteral("D"), i.actionDim},
        {QStringLiteral("F"), i.featureDim},
        {QStringLiteral("signals"), QJsonArray::fromStringList(i.signalNames)},
        {QStringLiteral("cameras"), QJsonArray::fromStringList(i.cameraNames)},
        {QStringLiteral("notes"), QJsonArray::fromStringList(i.notes)},
        {QStringLiteral("trajectory_count"), s.trajectories},
        {QStringLiteral("success_rate"), s.withOutcome ? QJsonValue(s.successRate()) : QJsonValue()},
        {QStringLiteral("env_steps"), lengthJson(s.envSteps)},
        {QStringLiteral("timestamps"), lengthJson(s.timestamps)},
        {QStringLiteral("tasks"), tasks},
        {QStringLiteral("trajectories"), trajectories},
    };
}

QString summaryToText(const DatasetSummary &s, const RolloutDataset &dataset, int maxTrajectories)
{
    QString text;
    QTextStream out(&text);
    const DatasetInfo &i = s.info;
    out << "file        " << i.path << "\n";
    out << "format      " << i.format << (i.formatVersion ? QStringLiteral(" v%1").arg(i.formatVersion) : QString()) << "\n";
    out << "policy      " << (i.policy.isEmpty() ? QStringLiteral("(unknown)") : i.policy) << "\n";
    out << "H, K, D, F  " << i.chunkSize << ", " << i.execSteps << ", " << i.actionDim << ", " << i.featureDim << "\n";
    out << "trajectories " << s.trajectories;
    if (s.withOutcome)
        out << QStringLiteral(", success rate %1 % (%2 of %3)").arg(100.0 * s.successRate(), 0, 'f', 1).arg(s.successes).arg(s.withOutcome);
    out << "\n";
    out << QStringLiteral("env steps   min %1, median %2, mean %3, max %4\n").arg(s.envSteps.min).arg(s.envSteps.median).arg(s.envSteps.mean, 0, 'f', 1).arg(s.envSteps.max);
    out << QStringLiteral("timestamps  min %1, median %2, mean %3, max %4\n").arg(s.timestamps.min).arg(s.timestamps.median).arg(s.timestamps.mean, 0, 'f', 1).arg(s.timestamps.max);
    out << QStringLiteral("carry       features %1, chunks %2, actions %3, in-file frames %4, video %5, ground truth %6\n")
               .arg(s.withFeatures).arg(s.withChunks).arg(s.withActions).arg(s.withFramesInFile).arg(s.withVideo).arg(s.withGroundTruth);
    if (!i.signalNames.isEmpty())
        out << "signals     " << i.signalNames.join(QStringLiteral(", ")) << "\n";
    if (!i.cameraNames.isEmpty())
        out << "cameras     " << i.cameraNames.join(QStringLiteral(", ")) << "\n";
    for (const QString &note : i.notes)
        out << "note        " << note << "\n";
    out << "tasks\n";
    for (const auto &row : s.tasks)
        out << QStringLiteral("  %1  %2 trajectories, %3 successes  %4\n").arg(row.taskId, 3).arg(row.trajectories, 4).arg(row.successes, 4).arg(row.task);
    out << "trajectories" << (s.trajectories > maxTrajectories ? QStringLiteral(" (first %1; --json lists all)").arg(maxTrajectories) : QString()) << "\n";
    int shown = 0;
    for (const TrajectoryInfo &t : dataset.trajectories()) {
        if (shown++ >= maxTrajectories && t.problems.isEmpty())
            continue;
        QStringList parts;
        parts << QStringLiteral("N=%1 T=%2").arg(t.numSamples).arg(t.numTimestamps);
        parts << (t.hasSuccess ? (t.success ? QStringLiteral("success") : QStringLiteral("failure")) : QStringLiteral("outcome unknown"));
        if (t.hasFeatures) parts << QStringLiteral("features");
        if (t.hasChunks) parts << QStringLiteral("chunks");
        if (t.hasActions) parts << QStringLiteral("actions");
        parts << frameText(t);
        out << "  " << t.key << "  " << parts.join(QStringLiteral(", ")) << "\n";
        for (const QString &n : t.notes)
            out << "      note: " << n << "\n";
        for (const QString &p : t.problems)
            out << "      problem: " << p << "\n";
    }
    if (s.withProblems)
        out << s.withProblems << " trajectories have problems (listed above)\n";
    return text;
}

} // namespace failurespot
