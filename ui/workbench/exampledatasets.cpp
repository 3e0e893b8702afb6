#include "exampledatasets.h"

#include <QDir>
#include <QFileInfo>

namespace failurespot {

QString exampleDataFolder()
{
    const QString fromEnvironment = qEnvironmentVariable("FAILURESPOT_EXAMPLES");
    if (!fromEnvironment.isEmpty())
        return fromEnvironment;
#ifdef FS_EXAMPLE_DATA
    return QStringLiteral(FS_EXAMPLE_DATA);
#else
    return {};
#endif
}

QList<ExampleDataset> findExampleDatasets(const QString &folder)
{
    QList<ExampleDataset> out;
    if (folder.isEmpty())
        return out;
    const QDir root(folder);
    const QString pi0 = root.filePath(QStringLiteral("pi0-libero10"));
    if (QFileInfo(pi0).isDir())
        out.append({QString(), QStringLiteral("pi0 on LIBERO-10 (real rollout statistics)"), pi0,
                    QStringLiteral("500 real pi0 rollouts on the 10 LIBERO-10 tasks: per-step statistics and outcomes, "
                                   "no frames")});
    const QDir robocasa(root.filePath(QStringLiteral("pi05-robocasa")));
    const QString group = QStringLiteral("pi0.5 on RoboCasa (real hidden states)");
    for (const QFileInfo &file : robocasa.entryInfoList({QStringLiteral("*.h5")}, QDir::Files, QDir::Name))
        out.append({group, file.completeBaseName(), file.absoluteFilePath(),
                    QStringLiteral("pi0.5 rollouts of the RoboCasa task %1: 1024-d hidden states and ten action "
                                   "statistics per policy query, no frames")
                        .arg(file.completeBaseName())});
    return out;
}

} // namespace failurespot
