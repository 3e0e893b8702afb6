#include "projectlocations.h"

#include "labelstore.h"
#include "storebackend.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace failurespot {

namespace {

QString userDataLocation()
{
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return base.isEmpty() ? QDir::tempPath() + QStringLiteral("/failurespot") : base; // no home: still not the cwd
}

} // namespace

QString modelDirectoryFor(const QString &storeLocation, const QString &datasetFingerprint)
{
    if (!StoreBackend::isServerLocation(storeLocation))
        return storeLocation + QStringLiteral(".models");
    return QDir(userDataLocation()).filePath(QStringLiteral("models/") + datasetFingerprint);
}

QString workbenchLabelDatabasePath(const QString &datasetPath, bool *elsewhere)
{
    const QString beside = defaultLabelDatabasePath(datasetPath);
    const QFileInfo besideInfo(beside);
    const QFileInfo folder(besideInfo.absolutePath());
    const bool usable = besideInfo.exists() ? besideInfo.isWritable() : folder.isDir() && folder.isWritable();
    if (elsewhere)
        *elsewhere = !usable;
    return usable ? beside : userLabelDatabasePath(datasetPath);
}

QString userLabelDatabasePath(const QString &datasetPath)
{
    const QString beside = defaultLabelDatabasePath(datasetPath);
    const QString absolute = QFileInfo(datasetPath).absoluteFilePath();
    const QString hash = QString::fromLatin1(QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha256).toHex().left(12));
    const QString name = QFileInfo(beside).fileName();
    const QString dir = QDir(userDataLocation()).filePath(QStringLiteral("labels"));
    QDir().mkpath(dir);
    return QDir(dir).filePath(hash + u'-' + name);
}

} // namespace failurespot
