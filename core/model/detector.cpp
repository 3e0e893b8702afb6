#include "detector.h"

#include "network.h"

#include "data/dataerror.h"

#include <QCryptographicHash>
#include <QDataStream>
#include <QFile>
#include <QSaveFile>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace failurespot {

namespace {

constexpr char kMagic[8] = {'F', 'S', 'D', 'E', 'T', 'E', 'C', 'T'};
constexpr quint32 kVersion = 1;

void writeVector(QDataStream &out, const float *data, Eigen::Index size)
{
    out << qint64(size);
    out.writeRawData(reinterpret_cast<const char *>(data), int(size * sizeof(float)));
}

template <typename V>
void readVector(QDataStream &in, V &v)
{
    qint64 size = 0;
    in >> size;
    if (size < 0 || size > (qint64(1) << 31))
        throw std::runtime_error("bad vector size");
    v.resize(size);
    if (in.readRawData(reinterpret_cast<char *>(v.data()), int(size * sizeof(float))) != int(size * sizeof(float)))
        throw std::runtime_error("truncated");
}

} // namespace

void FeatureScaler::applyTo(Eigen::Ref<RowMatrixXf> rows) const
{
    if (!enabled())
        return;
    rows.rowwise() -= mean;
    rows.array().rowwise() *= inverseStd.array();
}

Eigen::VectorXf Detector::score(const Eigen::Ref<const RowMatrixXf> &features) const
{
    return scoreFromProbabilities(probabilities(features));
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

Eigen::VectorXf Detector::probabilities(const Eigen::Ref<const RowMatrixXf> &features) const
{
    auto network = Network::create(config);
    network->parameters() = parameters;
    Batch batch;
    batch.inputs = features;
    scaler.applyTo(batch.inputs);
    batch.offsets = {0, int(features.rows())};
    const Eigen::VectorXf logits = network->forward(batch, false, nullptr);
    return (1.0f / (1.0f + (-logits.array()).exp())).matrix();
}

void Detector::save(const QString &path) const
{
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
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write the model: %1").arg(file.errorString()));
    QDataStream header(&file);
    header.writeRawData(kMagic, sizeof(kMagic));
    header << kVersion << QCryptographicHash::hash(payload, QCryptographicHash::Sha256) << payload;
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
    if (version != kVersion)
        throw DataError(path, QString(), QString(),
                        QStringLiteral("model file version %1 is not supported (this build reads %2)").arg(version).arg(kVersion));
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
        if (in.status() != QDataStream::Ok)
            throw std::runtime_error("truncated");
        auto network = Network::create(d.config);
        if (network->parameters().size() != d.parameters.size())
            throw std::runtime_error("parameter count does not match the architecture");
    } catch (const std::exception &e) {
        throw DataError(path, QString(), QString(), QStringLiteral("the model file is malformed: %1").arg(QString::fromUtf8(e.what())));
    }
    return d;
}

} // namespace failurespot
