// fuzz_seeds OUT: writes seed inputs that only the project's own writers can make into
// OUT/<target>/ (scripts/fuzz copies the rest from ../shared/data and tests/fuzz/seeds/): a small
// native rollout file with features, chunks, signals, ground truth and an in-file camera, and
// model files of both detector kinds, as whole files and as the payloads fuzz_model_file wraps.
#include "data/rolloutwriter.h"
#include "model/detector.h"
#include "model/network.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include <cstdio>
#include <vector>

using namespace failurespot;

namespace {

void writeFile(const QString &path, const QByteArray &bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        qFatal("fuzz_seeds: cannot write %s", qPrintable(path));
}

QByteArray readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("fuzz_seeds: cannot read %s", qPrintable(path));
    return file.readAll();
}

void writeRollouts(const QString &path)
{
    DatasetInfo info;
    info.policy = QStringLiteral("fuzz-seed");
    info.chunkSize = 2;
    info.execSteps = 1;
    info.actionDim = 2;
    info.featureDim = 3;
    RolloutWriter writer(path, info);
    writer.setCompressionLevel(0);
    for (int k = 0; k < 2; ++k) {
        const int n = 4, t = 4;
        TrajectoryInfo ti;
        ti.key = QStringLiteral("demo_%1").arg(k);
        ti.taskId = 0;
        ti.task = QStringLiteral("pick");
        ti.numSamples = n;
        ti.numTimestamps = t;
        ti.success = k == 0;
        ti.hasSuccess = true;
        ti.hasGroundTruth = true;
        ti.gtTDev = k == 0 ? -1 : 2;
        ti.gtMode = k == 0 ? QStringLiteral("none") : QStringLiteral("drop");
        TrajectoryData data;
        data.chunkSize = 2;
        data.actionDim = 2;
        data.actions = RowMatrixXf::Constant(n, 2, 0.25f * float(k + 1));
        data.features = RowMatrixXf::Constant(t, 3, 0.5f);
        data.chunks = RowMatrixXf::Constant(t, 4, 0.1f);
        data.envStep = {0, 1, 2, 3};
        data.signals[QStringLiteral("chunk_mse")] = Eigen::VectorXf::Constant(t, 0.01f);
        std::vector<std::uint8_t> rgb(size_t(n) * 2 * 3 * 3, std::uint8_t(40 * k));
        writer.writeTrajectory(ti, data, FrameBlock{rgb.data(), n, 2, 3});
    }
    writer.finish();
}

void writeModels(const QString &folder)
{
    QDir().mkpath(folder);
    for (int variant = 0; variant < 3; ++variant) {
        // An MLP, an LSTM, and an MLP with a task projection (a version 3 file).
        const DetectorKind kind = variant == 1 ? DetectorKind::Lstm : DetectorKind::Mlp;
        Detector d;
        d.config.kind = kind;
        d.config.inputDim = 3;
        d.config.hiddenLayers = {4};
        d.config.lstmHidden = 4;
        d.scaler.mean = Eigen::RowVectorXf::Zero(3);
        d.scaler.inverseStd = Eigen::RowVectorXf::Ones(3);
        d.parameters = Eigen::VectorXf::Constant(Network::create(d.config)->parameters().size(), 0.1f);
        if (variant == 2) {
            d.method = QStringLiteral("TaskProject-MLP");
            d.taskProjection = TaskProjection(Eigen::RowVectorXf::Zero(3), Eigen::RowVectorXf::Ones(3), Eigen::MatrixXf::Identity(3, 1));
        }
        const QString name = variant == 0 ? QStringLiteral("mlp") : variant == 1 ? QStringLiteral("lstm") : QStringLiteral("projected");
        const QString model = QDir(folder).filePath(name + QStringLiteral(".fsmodel"));
        d.save(model);
        const QByteArray file = readFile(model);
        QFile::remove(model);
        // fuzz_model_file: an odd first byte takes the rest as the file; an even one takes the
        // bytes after the second as the payload (after magic, version, digest and length), the
        // second choosing the version (1 + byte % 3).
        writeFile(QDir(folder).filePath(name + QStringLiteral("-file")), QByteArray(1, '\1') + file);
        const qsizetype header = 8 + 4 + 4 + 32 + 4;
        const QByteArray version(1, char(variant == 2 ? 2 : 0));
        writeFile(QDir(folder).filePath(name + QStringLiteral("-payload")), QByteArray(1, '\0') + version + file.mid(header));
    }
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication application(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: fuzz_seeds OUT\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    const QString rollouts = out.filePath(QStringLiteral("hdf5_bytes/native-seed.h5"));
    QDir().mkpath(QFileInfo(rollouts).absolutePath());
    writeRollouts(rollouts);
    writeModels(out.filePath(QStringLiteral("model_file")));
    return 0;
}
