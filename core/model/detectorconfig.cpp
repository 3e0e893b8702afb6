#include "detectorconfig.h"

#include <QStringList>

namespace failurespot {

QString detectorKindName(DetectorKind kind)
{
    return kind == DetectorKind::Mlp ? QStringLiteral("mlp") : QStringLiteral("lstm");
}

bool parseDetectorKind(const QString &name, DetectorKind &kind)
{
    if (name == QLatin1String("mlp"))
        kind = DetectorKind::Mlp;
    else if (name == QLatin1String("lstm"))
        kind = DetectorKind::Lstm;
    else
        return false;
    return true;
}

QString DetectorConfig::describe() const
{
    if (kind == DetectorKind::Lstm)
        return QStringLiteral("LSTM(F=%1, hidden=%2) -> Linear -> sigmoid").arg(inputDim).arg(lstmHidden);
    QStringList widths;
    for (int w : hiddenLayers)
        widths << QString::number(w);
    return QStringLiteral("MLP(F=%1, hidden=[%2], dropout=%3) -> sigmoid")
        .arg(inputDim)
        .arg(widths.join(QStringLiteral(", ")))
        .arg(dropout);
}

} // namespace failurespot
