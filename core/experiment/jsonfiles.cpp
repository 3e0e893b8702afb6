#include "jsonfiles.h"

#include "data/dataerror.h"

#include <QJsonDocument>
#include <QSaveFile>

namespace failurespot {

void writeJsonFile(const QString &path, const QJsonObject &o)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !f.commit())
        throw DataError(path, QString(), QString(), QStringLiteral("cannot write: %1").arg(f.errorString()));
}

} // namespace failurespot
