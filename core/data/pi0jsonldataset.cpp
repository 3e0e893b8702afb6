#include "pi0jsonldataset.h"

#include "dataerror.h"
#include "naturalorder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// pi0's LIBERO configuration: 50-step chunks of 7-D actions, 5 executed per policy query.
constexpr int kChunkSize = 50, kExecSteps = 5, kActionDim = 7;
const QByteArray kStepsKey = QByteArrayLiteral("\"steps\"");
const char *const kHeaderKeys[] = {"episode_id", "task_id", "task_description", "success", "length"};

// A value as an error message shows it: numbers by value, everything else by type.
QString describe(const QJsonValue &v)
{
    static const char *const types[] = {"null", "a boolean", "", "a string", "an array", "an object"};
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', 10);
    return v.isUndefined() ? QStringLiteral("missing") : QLatin1String(types[v.type()]);
}

bool isInteger(const QJsonValue &v, double minimum)
{
    const double d = v.toDouble();
    return v.isDouble() && d == std::trunc(d) && d >= minimum && d <= 2147483647.0;
}

// Where a parse error sits, named from the text before it: the last key, and inside "steps" the
// step index, so a user can find the spot in a line of 100 kB. Steps hold no nested objects,
// so counting '{' since "steps" gives the step.
QString locateField(const QByteArray &line, qsizetype offset)
{
    const QByteArrayView before = QByteArrayView(line).first(std::clamp<qsizetype>(offset, 0, line.size()));
    const auto lastKey = [&](qsizetype from) -> QString {
        const qsizetype colon = before.lastIndexOf(QByteArrayView("\":"));
        const qsizetype open = colon > 0 ? before.lastIndexOf('"', colon - 1) : -1;
        if (open < from)
            return {};
        return QString::fromUtf8(before.sliced(open + 1, colon - open - 1));
    };
    const qsizetype steps = before.indexOf(kStepsKey);
    if (steps < 0)
        return lastKey(0);
    const auto step = std::count(before.begin() + steps, before.end(), '{') - 1;
    if (step < 0)
        return QStringLiteral("steps");
    const QString key = lastKey(before.lastIndexOf('{'));
    return QStringLiteral("steps[%1]").arg(step) + (key.isEmpty() ? QString() : u'.' + key);
}

QString parseMessage(const QByteArray &line, const QJsonParseError &error)
{
    // Python's json writes NaN and Infinity; QJsonDocument calls them "illegal number".
    const qsizetype colon = line.lastIndexOf(':', std::max(error.offset - 1, 0));
    const QByteArray value = line.mid(colon + 1, 12).trimmed();
    for (const char *literal : {"NaN", "Infinity", "-Infinity"})
        if (colon >= 0 && value.startsWith(literal))
            return QStringLiteral("non-finite value %1 (NaN and Inf are not allowed)")
                .arg(QLatin1String(literal));
    if (error.offset >= line.size())
        return QStringLiteral("the line ends early, at byte %1 (truncated file?): %2")
            .arg(line.size()).arg(error.errorString());
    return QStringLiteral("malformed JSON at byte %1 of the line: %2")
        .arg(error.offset).arg(error.errorString());
}

// The header is everything before "steps"; closing it with '}' and parsing only that keeps
// opening fast. Falls back to the whole line when the keys are in another order.
QJsonObject parseHeader(const QByteArray &line, QJsonParseError *error, bool *complete)
{
    *complete = false;
    if (const qsizetype steps = line.indexOf(kStepsKey); steps > 0) {
        QByteArray head = line.left(steps).trimmed();
        if (head.endsWith(','))
            head.chop(1);
        head += '}';
        QJsonParseError headError;
        const QJsonDocument doc = QJsonDocument::fromJson(head, &headError);
        const QJsonObject object = doc.object();
        if (headError.error == QJsonParseError::NoError
            && std::all_of(std::begin(kHeaderKeys), std::end(kHeaderKeys),
                           [&](const char *k) { return object.contains(QLatin1String(k)); })) {
            error->error = QJsonParseError::NoError;
            return object;
        }
    }
    const QJsonDocument doc = QJsonDocument::fromJson(line, error);
    *complete = error->error == QJsonParseError::NoError;
    return doc.object();
}

} // namespace

bool Pi0JsonlDataset::canOpen(const QString &path)
{
    const QFileInfo fi(path);
    if (fi.isDir())
        return !QDir(path).entryList({QStringLiteral("task_*.jsonl")}, QDir::Files | QDir::System).isEmpty();
    // A missing .jsonl still belongs here, so the constructor can say it is missing.
    return path.endsWith(QLatin1String(".jsonl"), Qt::CaseInsensitive);
}

const QStringList &Pi0JsonlDataset::featureNames()
{
    static const QStringList names = {
        QStringLiteral("action_norm"), QStringLiteral("chunk_mse"), QStringLiteral("action_jerk"),
        QStringLiteral("gripper_oscillation"), QStringLiteral("denoising_curvature"),
        QStringLiteral("eef_z"), QStringLiteral("eef_z_vel"), QStringLiteral("eef_speed_3d"),
        QStringLiteral("gripper_qpos_mean"), QStringLiteral("gripper_qpos_vel"),
        QStringLiteral("chunk_mse_mmd")};
    return names;
}

Pi0JsonlDataset::Pi0JsonlDataset(const QString &path)
{
    const QFileInfo fi(path);
    m_info.path = fi.absoluteFilePath();
    if (!fi.exists())
        throw DataError(m_info.path, {}, {}, QStringLiteral("no such file or folder"));
    QStringList files;
    if (fi.isDir()) {
        const QDir dir(m_info.path);
        // System lists dangling symlinks too, so a broken link is reported instead of skipped.
        for (const QString &name : dir.entryList({QStringLiteral("task_*.jsonl")}, QDir::Files | QDir::System))
            files << dir.filePath(name);
        if (files.isEmpty())
            throw DataError(m_info.path, {}, {}, QStringLiteral("no task_*.jsonl files in this folder"));
        sortNaturally(files); // task_2 before task_10
    } else {
        files << m_info.path;
    }
    for (const QString &file : files)
        indexFile(file);
    if (m_trajectories.empty())
        throw DataError(m_info.path, {}, {}, QStringLiteral("no lines (expected one JSON object per line)"));

    m_keyIndex.clear(); // only needed while opening
    m_info.format = QStringLiteral("pi0-libero-jsonl");
    m_info.formatVersion = 0;
    m_info.policy = QStringLiteral("pi0");
    m_info.chunkSize = kChunkSize;
    m_info.execSteps = kExecSteps;
    m_info.actionDim = kActionDim;
    m_info.featureDim = int(featureNames().size());
    m_info.signalNames = {QStringLiteral("chunk_mse"), QStringLiteral("action_norm")};
    m_info.notes << QStringLiteral("per-step statistics only: no hidden states, action chunks or frames")
                 << QStringLiteral("chunk_mse stands in for the chunk-consistency signal and "
                                   "action_norm for the executed-magnitude signal");
}

void Pi0JsonlDataset::indexFile(const QString &file)
{
    QFile f(file);
    const QByteArray all = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    if (f.error() != QFileDevice::NoError)
        throw DataError(file, {}, {}, QStringLiteral("cannot read: %1").arg(f.errorString()));
    int lineNumber = 0;
    for (qsizetype pos = 0; pos < all.size();) {
        qsizetype end = all.indexOf('\n', pos);
        if (end < 0)
            end = all.size();
        ++lineNumber;
        qsizetype length = end - pos;
        if (length > 0 && all[end - 1] == '\r')
            --length;
        const QByteArray text = all.mid(pos, length);
        if (!text.trimmed().isEmpty()) // blank lines (a trailing newline) are not trajectories
            addLine(file, text, pos, lineNumber);
        pos = end + 1;
    }
}

void Pi0JsonlDataset::addLine(const QString &file, const QByteArray &text, qint64 offset, int lineNumber)
{
    TrajectoryInfo t;
    t.index = int(m_trajectories.size());
    t.hasFeatures = true;
    LineRef ref{file, offset, qint64(text.size()), lineNumber, QStringLiteral("line %1").arg(lineNumber), {}, {}};
    t.key = QFileInfo(file).fileName() + u':' + QString::number(lineNumber);

    QList<std::pair<QString, QString>> problems; // field, message
    QJsonParseError error;
    bool complete = false;
    const QJsonObject h = parseHeader(text, &error, &complete);
    if (error.error != QJsonParseError::NoError) {
        problems.append({locateField(text, error.offset), parseMessage(text, error)});
    } else if (h.isEmpty() && !text.trimmed().startsWith('{')) {
        problems.append({QString(), QStringLiteral("the line is not a JSON object")});
    } else {
        const auto value = [&](const char *field) { return h.value(QLatin1String(field)); };
        const auto check = [&](const char *field, bool ok, const char *expected) {
            if (!ok)
                problems.append({QLatin1String(field), QStringLiteral("is %1, expected %2")
                                                           .arg(describe(value(field)), QLatin1String(expected))});
            return ok;
        };
        // Both ids are checked (no short-circuit) so both problems are reported.
        const bool idsOk = check("episode_id", isInteger(value("episode_id"), 0), "an integer >= 0")
                           & check("task_id", isInteger(value("task_id"), 0), "an integer >= 0");
        if (idsOk) {
            t.taskId = value("task_id").toInt();
            const QString key = QStringLiteral("task%1_ep%2").arg(t.taskId).arg(value("episode_id").toInt());
            // Keys must be unique for indexOf(); a repeat keeps its line as key and is flagged.
            if (const auto first = m_keyIndex.constFind(key); first != m_keyIndex.constEnd()) {
                const LineRef &other = m_lines[*first];
                problems.append({QStringLiteral("episode_id"),
                                 QStringLiteral("duplicate of trajectory '%1' (%2 line %3)")
                                     .arg(key, QFileInfo(other.file).fileName()).arg(other.lineNumber)});
            } else {
                m_keyIndex.insert(key, t.index);
                t.key = ref.name = key;
            }
        }
        if (check("task_description", value("task_description").isString(), "a string"))
            t.task = value("task_description").toString();
        if (check("success", value("success").isBool(), "a boolean")) {
            t.success = value("success").toBool();
            t.hasSuccess = true;
        }
        if (check("length", isInteger(value("length"), 1), "an integer >= 1"))
            t.numSamples = t.numTimestamps = value("length").toInt();
        // Only the header was parsed; a cut-off line shows in its last character.
        if (!complete && !text.trimmed().endsWith('}'))
            problems.append({locateField(text, text.size()),
                             QStringLiteral("the line ends early, at byte %1 (truncated file?)").arg(text.size())});
    }
    for (const auto &[field, message] : problems)
        t.problems << DataError::format(file, ref.name, field, message);
    if (!problems.isEmpty())
        std::tie(ref.problemField, ref.problemMessage) = problems.first();
    m_trajectories.push_back(std::move(t));
    m_lines.push_back(std::move(ref));
}

TrajectoryData Pi0JsonlDataset::loadTrajectory(int index) const
{
    if (index < 0 || index >= size())
        throw DataError(m_info.path, QString::number(index), {},
                        QStringLiteral("no such trajectory (the dataset has %1)").arg(size()));
    const LineRef &ref = m_lines[index];
    if (!m_trajectories[index].problems.isEmpty())
        throw DataError(ref.file, ref.name, ref.problemField, ref.problemMessage);
    QByteArray text;
    {
        std::lock_guard lock(m_mutex);
        QFile f(ref.file);
        if (!f.open(QIODevice::ReadOnly) || !f.seek(ref.offset))
            throw DataError(ref.file, ref.name, {}, QStringLiteral("cannot read: %1").arg(f.errorString()));
        text = f.read(ref.length);
    }
    if (text.size() != ref.length)
        throw DataError(ref.file, ref.name, {}, QStringLiteral("the file is shorter than when it was opened"));
    QJsonParseError error;
    const QJsonObject object = QJsonDocument::fromJson(text, &error).object();
    if (error.error != QJsonParseError::NoError)
        throw DataError(ref.file, ref.name, locateField(text, error.offset), parseMessage(text, error));

    const auto fail = [&](const QString &field, const QString &message) {
        return DataError(ref.file, ref.name, field, message);
    };
    const QString stepsKey = QStringLiteral("steps");
    const int T = m_trajectories[index].numTimestamps;
    if (!object[stepsKey].isArray())
        throw fail(stepsKey, QStringLiteral("is %1, expected an array").arg(describe(object[stepsKey])));
    const QJsonArray steps = object[stepsKey].toArray();
    if (steps.size() != T)
        throw fail(stepsKey, QStringLiteral("has %1 steps but length is %2").arg(steps.size()).arg(T));

    const QStringList &names = featureNames();
    TrajectoryData data;
    data.chunkSize = kChunkSize;
    data.actionDim = kActionDim;
    data.features.resize(T, names.size());
    data.envStep.resize(T);
    for (int k = 0; k < T; ++k) {
        const QString where = QStringLiteral("steps[%1]").arg(k);
        if (!steps[k].isObject())
            throw fail(where, QStringLiteral("is %1, expected an object").arg(describe(steps[k])));
        const QJsonObject step = steps[k].toObject();
        const QJsonValue t = step[QStringLiteral("t")];
        if (!t.isDouble() || t.toDouble() != k) // envStep below relies on t being the step index
            throw fail(where + QStringLiteral(".t"), QStringLiteral("is %1, expected %2").arg(describe(t)).arg(k));
        for (int c = 0; c < names.size(); ++c) {
            const QJsonValue v = step[names[c]];
            const float f = float(v.toDouble());
            if (!v.isDouble() || !std::isfinite(f))
                throw fail(where + u'.' + names[c],
                           QLatin1String(v.isDouble() ? "is %1, outside the float range" : "is %1, expected a number")
                               .arg(describe(v)));
            data.features(k, c) = f;
        }
        data.envStep[k] = k;
    }
    data.signals[QStringLiteral("chunk_mse")] = data.features.col(1);
    data.signals[QStringLiteral("action_norm")] = data.features.col(0);
    return data;
}

cv::Mat Pi0JsonlDataset::readFrame(int index, int frameIndex) const
{
    const bool valid = index >= 0 && index < size();
    throw DataError(valid ? m_lines[index].file : m_info.path,
                    valid ? m_lines[index].name : QString::number(index), QStringLiteral("frames"),
                    QStringLiteral("frame %1 requested, but pi0 JSON-lines rollouts have no frames").arg(frameIndex));
}

} // namespace failurespot
