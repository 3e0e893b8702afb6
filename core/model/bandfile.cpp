#include "bandfile.h"

#include "data/dataerror.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>

namespace failurespot {

ConformalBand readBandFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw DataError(path, QString(), QString(), QStringLiteral("cannot read the band: %1").arg(f.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (!doc.isObject())
        throw DataError(path, QString(), QString(),
                        QStringLiteral("not a band file (%1); write one with `failurespot-cli band --explain FILE.json`")
                            .arg(doc.isNull() ? error.errorString() : QStringLiteral("not a JSON object")));
    const QJsonObject o = doc.object();
    const QJsonArray values = o.value(QStringLiteral("band")).toArray();
    if (values.isEmpty())
        throw DataError(path, QString(), QStringLiteral("band"), QStringLiteral("missing or empty: expected b(t), one number per timestep"));
    ConformalBand b;
    b.alpha = o.value(QStringLiteral("alpha")).toDouble(std::nan(""));
    const QJsonValue h = o.value(QStringLiteral("h"));
    b.h = h.isString() && h.toString() == QLatin1String("inf") ? std::numeric_limits<double>::infinity() : h.toDouble(std::nan(""));
    b.band.resize(values.size());
    for (qsizetype t = 0; t < values.size(); ++t) {
        // A band with h = inf is all +inf, which JSON writes as null.
        if (values[t].isNull() && std::isinf(b.h)) {
            b.band[t] = std::numeric_limits<double>::infinity();
            continue;
        }
        if (!values[t].isDouble())
            throw DataError(path, QString(), QStringLiteral("band"), QStringLiteral("entry %1 is not a number").arg(t));
        b.band[t] = values[t].toDouble();
    }
    return b;
}

} // namespace failurespot
