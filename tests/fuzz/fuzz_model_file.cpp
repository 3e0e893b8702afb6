// Model files (core/model/detector: Detector::load), then the loaded detector scoring a short
// trajectory as the workbench and `monitor` do. The payload sits behind a SHA-256 digest that a
// mutation would never match, so the first input byte chooses: odd, the input is the whole
// file; even, the rest is the payload and this target writes the header (magic, version 1, 2 or
// 3 from the second byte, digest) around it, so the payload's parser is what gets fuzzed.
#include "fuzztarget.h"

#include "data/dataerror.h"
#include "model/detector.h"

#include <QCryptographicHash>
#include <QDataStream>
#include <QIODevice>

using namespace failurespot;

namespace {

QByteArray withHeader(quint32 version, const QByteArray &payload)
{
    QByteArray file;
    QDataStream out(&file, QIODevice::WriteOnly);
    out.writeRawData("FSDETECT", 8);
    out << version << QCryptographicHash::hash(payload, QCryptographicHash::Sha256) << payload;
    return file;
}

} // namespace

FS_FUZZ_TARGET(model_file)
{
    if (size < 2)
        return 0;
    const QByteArray input = fuzz::bytesOf(data, size);
    const QByteArray file = (data[0] & 1) ? input.mid(1) : withHeader(1 + data[1] % 3, input.mid(2));
    fuzz::scratchFolder();
    const QString path = fuzz::writeScratchFile(QStringLiteral("model.fsmodel"), file);
    try {
        const Detector detector = Detector::load(path);
        if (detector.config.inputDim <= 256) {
            RowMatrixXf features = RowMatrixXf::Constant(3, detector.config.inputDim, 0.5f);
            detector.score(features);
        }
    } catch (const DataError &) {
    }
    return 0;
}
