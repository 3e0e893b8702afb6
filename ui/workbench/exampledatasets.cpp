#include "exampledatasets.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMap>
#include <QMenu>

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

void fillExampleMenu(QMenu *menu, const std::function<void(const QString &path)> &open)
{
    menu->setObjectName(QStringLiteral("exampleMenu"));
    menu->setToolTipsVisible(true);
    const QList<ExampleDataset> examples = findExampleDatasets(exampleDataFolder());
    QMap<QString, QMenu *> groups;
    for (const ExampleDataset &e : examples) {
        QMenu *parent = menu;
        if (!e.group.isEmpty()) {
            if (!groups.contains(e.group))
                groups[e.group] = menu->addMenu(e.group);
            parent = groups[e.group];
        }
        QAction *a = parent->addAction(e.title, menu, [open, path = e.path] { open(path); });
        a->setToolTip(e.description);
        a->setStatusTip(e.description);
    }
    if (examples.isEmpty())
        menu->addAction(QCoreApplication::translate("ExampleDatasets", "No examples found in %1").arg(exampleDataFolder()))
            ->setEnabled(false);
}

} // namespace failurespot
