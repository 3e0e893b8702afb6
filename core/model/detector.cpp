#include "detector.h"

#include "network.h"

#include "data/dataerror.h"

#include <QCryptographicHash>
#include <QDataStream>
#include <QFile>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace failurespot {

namespace {

constexpr char kMagic[8] = {'F', 'S', 'D', 'E', 'T', 'E', 'C', 'T'};
// Version 2 appends the trajectory method's name and the task statistics to version 1's
// payload; a detector without them is still written as version 1, which every build reads.
// Version 3 appends the task projection to version 2's: written only for a projected detector,
// so version 2 builds refuse it rather than score without the projection.
constexpr quint32 kPlainVersion = 1;
constexpr quint32 kTransferVersion = 2;
constexpr quint32 kProjectionVersion = 3;

void writeVector(QDataStream &out, const float *data, Eigen::Index size)
{
    out << qint64(size);
    out.writeRawData(reinterpret_cast<const char *>(data), int(size * sizeof(float)));
}

// What the weight matrices alone take (biases left out, so a valid file always holds at least
// this many): a file holding fewer is refused before Network::create, which would otherwise
// allocate a corrupt architecture's weights (up to 2^38 of them) to find the mismatch.
qint64 minimumParameters(const DetectorConfig &config)
{
    if (config.kind == DetectorKind::Lstm)
        return 4 * qint64(config.lstmHidden) * (qint64(config.inputDim) + config.lstmHidden);
    qint64 count = 0, width = config.inputDim;
    for (int w : config.hiddenLayers) {
        count += width * w;
        width = w;
    }
    return count;
}

template <typename V>
void readVector(QDataStream &in, V &v)
{
    qint64 size = 0;
    in >> size;
    if (size < 0 || size > (qint64(1) << 31))
        throw std::runtime_error("bad vector size");
    // Refused before the allocation: a count beyond the bytes left would have a few bytes of a
    // corrupt file ask for gigabytes.
    if (size * qint64(sizeof(float)) > in.device()->bytesAvailable())
        throw std::runtime_error("vector longer than the rest of the file");
    v.resize(size);
    if (in.readRawData(reinterpret_cast<char *>(v.data()), int(size * sizeof(float))) != int(size * sizeof(float)))
        throw std::runtime_error("truncated");
}

// The task statistics travel as the normaliser's own JSON (compact; doubles round-trip
// exactly), so a loaded detector keeps updating them where training stopped.
void writeTransferState(QDataStream &out, const Detector &d)
{
    out << d.method << bool(d.taskNormalizer);
    if (d.taskNormalizer)
        out << QJsonDocument(d.taskNormalizer->toJson()).toJson(QJsonDocument::Compact);
}

// Every count and moment finite and in range, so a damaged state is refused at load and not
// turned into NaN scores later. Throws std::runtime_error naming the field.
void checkStatistics(const TaskStatistics &s, const QString &field)
{
    if (s.count < 0)
        throw std::runtime_error(QStringLiteral("%1.count is negative").arg(field).toStdString());
    if (s.count == 0)
        return;
    if (!s.mean.allFinite())
        throw std::runtime_error(QStringLiteral("%1.mean holds a non-finite value").arg(field).toStdString());
    if (!s.m2.allFinite() || (s.m2.array() < 0.0).any())
        throw std::runtime_error(QStringLiteral("%1.m2 holds a negative or non-finite value").arg(field).toStdString());
    if (!s.comoment.allFinite())
        throw std::runtime_error(QStringLiteral("%1.comoment holds a non-finite value").arg(field).toStdString());
}

void readTransferState(QDataStream &in, Detector &d)
{
    bool hasNormalizer = false;
    in >> d.method >> hasNormalizer;
    if (!hasNormalizer)
        return;
    QByteArray json;
    in >> json;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (!doc.isObject())
        throw std::runtime_error(QStringLiteral("task_normalizer is not a JSON object (%1)").arg(error.errorString()).toStdString());
    try {
        d.taskNormalizer = TaskNormalizer::fromJson(doc.object());
    } catch (const std::exception &e) {
        QString why = QString::fromUtf8(e.what());
        why.remove(QRegularExpression(QStringLiteral("^task normaliser: ")));
        throw std::runtime_error(QStringLiteral("task_normalizer: %1").arg(why).toStdString());
    }
    if (d.taskNormalizer->width() != d.config.inputDim)
        throw std::runtime_error(QStringLiteral("task_normalizer.width is %1, but the detector reads F = %2")
                                     .arg(d.taskNormalizer->width())
                                     .arg(d.config.inputDim)
                                     .toStdString());
    if (d.taskNormalizer->pooled().count == 0)
        throw std::runtime_error("task_normalizer.pooled has no rows: there is no fallback for a task never seen");
    checkStatistics(d.taskNormalizer->pooled(), QStringLiteral("task_normalizer.pooled"));
    for (const auto &[task, statistics] : d.taskNormalizer->tasks())
        checkStatistics(statistics, QStringLiteral("task_normalizer.tasks[%1]").arg(task));
}

// The projection as float vectors (what apply() reads, so a loaded one maps bit for bit).
void writeProjection(QDataStream &out, const TaskProjection &p)
{
    writeVector(out, p.mean().data(), p.mean().size());
    writeVector(out, p.scale().data(), p.scale().size());
    out << qint32(p.removedDirections());
    writeVector(out, p.directions().data(), p.directions().size());
}

void readProjection(QDataStream &in, Detector &d)
{
    Eigen::RowVectorXf mean, scale;
    Eigen::VectorXf directions;
    qint32 count = 0;
    try {
        readVector(in, mean);
        readVector(in, scale);
        in >> count;
        readVector(in, directions);
    } catch (const std::exception &e) {
        throw std::runtime_error(QStringLiteral("task_projection: %1").arg(QString::fromUtf8(e.what())).toStdString());
    }
    if (in.status() != QDataStream::Ok)
        throw std::runtime_error("task_projection is truncated");
    const Eigen::Index width = d.config.inputDim;
    if (mean.size() != width)
        throw std::runtime_error(QStringLiteral("task_projection.mean has %1 values, but the detector reads F = %2")
                                     .arg(mean.size()).arg(width).toStdString());
    if (count < 0 || count > width || directions.size() != width * count)
        throw std::runtime_error(QStringLiteral("task_projection.directions holds %1 values, not F = %2 times the count %3")
                                     .arg(directions.size()).arg(width).arg(count).toStdString());
    try {
        d.taskProjection = TaskProjection(mean, scale, directions.reshaped(width, count));
    } catch (const std::exception &e) {
        throw std::runtime_error(QStringLiteral("task_projection.%1").arg(QString::fromUtf8(e.what()).remove(QLatin1Char('\''))).toStdString());
    }
}

} // namespace

QString taskKey(int taskId)
{
    return QString::number(taskId);
}

void FeatureScaler::applyTo(Eigen::Ref<RowMatrixXf> rows) const
{
    if (!enabled())
        return;
    rows.rowwise() -= mean;
    rows.array().rowwise() *= inverseStd.array();
}

void Detector::requireTaskStatistics() const
{
    if (taskNormalizer)
        return;
    if (taskProjection)
        throw std::invalid_argument("this detector maps every task by one projection (TaskProject-MLP needs nothing of a new "
                                    "task): it has no task statistics to update");
    throw std::invalid_argument("this detector has no task statistics to update (train it with a task-normalised method)");
}

void Detector::normalise(Eigen::Ref<RowMatrixXf> rows, const QString &task) const
{
    if (taskProjection)
        taskProjection->applyTo(rows);
    if (taskNormalizer)
        taskNormalizer->applyTo(task, rows);
    else
        scaler.applyTo(rows);
}

Eigen::VectorXf Detector::score(const Eigen::Ref<const RowMatrixXf> &features, const QString &task) const
{
    return scoreFromProbabilities(probabilities(features, task));
}

Eigen::VectorXf Detector::scoreFromProbabilities(Eigen::VectorXf p) const
{
    if (scoresCumulatively()) {
        double sum = 0.0; // in double, as OnlineMonitor sums, so both agree on long episodes
        for (float &v : p)
            v = float(sum += v);
    }
    return p;
}

QString Detector::scoreName() const
{
    return scoresCumulatively() ? QStringLiteral("s_t = Σ p_τ") : QStringLiteral("p_t");
}

Eigen::VectorXf Detector::probabilities(const Eigen::Ref<const RowMatrixXf> &features, const QString &task) const
{
    auto network = Network::create(config);
    network->parameters() = parameters;
    Batch batch;
    batch.inputs = features;
    normalise(batch.inputs, task);
    batch.offsets = {0, int(features.rows())};
    const Eigen::VectorXf logits = network->forward(batch, false, nullptr);
    return (1.0f / (1.0f + (-logits.array()).exp())).matrix();
}

void Detector::save(const QString &path) const
{
    const bool hasTransferState = taskNormalizer || taskProjection || !method.isEmpty();
    const quint32 version = taskProjection ? kProjectionVersion : hasTransferState ? kTransferVersion : kPlainVersion;
    QByteArray payload;
    {
        QDataStream out(&payload, QIODevice::WriteOnly);
        out.setVersion(QDataStream::Qt_6_4);
        out.setFloatingPointPrecision(QDataStream::SinglePrecision);
        out << qint32(config.kind) << qint32(config.inputDim) << qint32(config.lstmHidden) << config.dropout;
        out << qint32(config.hiddenLayers.size());
        for (int w : config.hiddenLayers)
            out << qint32(w);
        writeVector(out, scaler.mean.data(), scaler.mean.size());
        writeVector(out, scaler.inverseStd.data(), scaler.inverseStd.size());
        out << weak.weights.eta1 << weak.weights.eta2 << weak.weights.beta << weak.sLow << weak.sHigh << weak.etaRule << weak.separability;
        out << qint32(trainedOn) << parent << notes;
        writeVector(out, parameters.data(), parameters.size());
        if (hasTransferState)
            writeTransferState(out, *this);
        if (taskProjection)
            writeProjection(out, *taskProjection);
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write the model: %1").arg(file.errorString()));
    QDataStream header(&file);
    header.writeRawData(kMagic, sizeof(kMagic));
    header << version << QCryptographicHash::hash(payload, QCryptographicHash::Sha256) << payload;
    if (!file.commit())
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write the model: %1").arg(file.errorString()));
}

Detector Detector::load(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot open the model: %1").arg(file.errorString()));
    QDataStream header(&file);
    char magic[sizeof(kMagic)] = {};
    if (header.readRawData(magic, sizeof(magic)) != int(sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0)
        throw DataError(path, QString(), QString(), QStringLiteral("not a FailureSpot model file"));
    quint32 version = 0;
    QByteArray digest, payload;
    header >> version;
    if (version < kPlainVersion || version > kProjectionVersion)
        throw DataError(path, QString(), QStringLiteral("version"),
                        QStringLiteral("model file version %1 is not supported (this build reads versions %2 to %3; a newer "
                                       "FailureSpot wrote it)")
                            .arg(version)
                            .arg(kPlainVersion)
                            .arg(kProjectionVersion));
    header >> digest >> payload;
    if (header.status() != QDataStream::Ok || QCryptographicHash::hash(payload, QCryptographicHash::Sha256) != digest)
        throw DataError(path, QString(), QString(), QStringLiteral("the model file is corrupt (checksum mismatch or truncated)"));
    Detector d;
    try {
        QDataStream in(payload);
        in.setVersion(QDataStream::Qt_6_4);
        in.setFloatingPointPrecision(QDataStream::SinglePrecision);
        qint32 kind = 0, inputDim = 0, hidden = 0, layers = 0, source = 0;
        in >> kind >> inputDim >> hidden >> d.config.dropout >> layers;
        d.config.kind = DetectorKind(kind);
        d.config.inputDim = inputDim;
        d.config.lstmHidden = hidden;
        d.config.hiddenLayers.clear();
        // Checked before the loop: a corrupt count would push two billion widths first.
        if (layers < 0 || layers >= 64)
            throw std::runtime_error("implausible architecture");
        for (qint32 i = 0; i < layers; ++i) {
            qint32 w = 0;
            in >> w;
            d.config.hiddenLayers.push_back(w);
        }
        const bool sane = (kind == 0 || kind == 1) && inputDim > 0 && inputDim < (1 << 20) && hidden > 0 &&
                          hidden < (1 << 14) && layers >= 0 && layers < 64 &&
                          std::all_of(d.config.hiddenLayers.begin(), d.config.hiddenLayers.end(),
                                      [](int w) { return w > 0 && w < (1 << 16); });
        if (!sane)
            throw std::runtime_error("implausible architecture");
        readVector(in, d.scaler.mean);
        readVector(in, d.scaler.inverseStd);
        in >> d.weak.weights.eta1 >> d.weak.weights.eta2 >> d.weak.weights.beta >> d.weak.sLow >> d.weak.sHigh >> d.weak.etaRule >> d.weak.separability;
        in >> source >> d.parent >> d.notes;
        d.trainedOn = LabelSource(source);
        readVector(in, d.parameters);
        if (version >= kTransferVersion)
            readTransferState(in, d);
        if (version >= kProjectionVersion)
            readProjection(in, d);
        if (in.status() != QDataStream::Ok)
            throw std::runtime_error("truncated");
        if (minimumParameters(d.config) > d.parameters.size())
            throw std::runtime_error("parameter count does not match the architecture");
        auto network = Network::create(d.config);
        if (network->parameters().size() != d.parameters.size())
            throw std::runtime_error("parameter count does not match the architecture");
    } catch (const std::exception &e) {
        throw DataError(path, QString(), QString(), QStringLiteral("the model file is malformed: %1").arg(QString::fromUtf8(e.what())));
    }
    return d;
}

} // namespace failurespot
