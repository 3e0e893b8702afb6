#pragma once

#include <QList>
#include <QString>

#include <functional>

class QMenu;

namespace failurespot {

// Real datasets a newcomer can open from File > Open example: the pi0 LIBERO-10 rollout
// statistics and each pi0.5 RoboCasa task with its hidden states. They live in the shared data
// folder beside the project (or $FAILURESPOT_EXAMPLES), not in the repository.
struct ExampleDataset
{
    QString group;       // submenu: "pi0.5 on RoboCasa (real hidden states)", "" = top level
    QString title;       // "pi0 on LIBERO-10 (real rollout statistics)", "TurnOnStove"
    QString path;        // file or folder to open
    QString description; // tooltip
};

// The folder examples are read from: $FAILURESPOT_EXAMPLES, else the build's default
// (FS_EXAMPLE_DATA, the shared data folder next to the source tree).
QString exampleDataFolder();

// The examples that exist under `folder`, in menu order; empty when none does.
QList<ExampleDataset> findExampleDatasets(const QString &folder);

// File > Open example: one entry per example of exampleDataFolder() (grouped in submenus),
// each calling `open` with its path; a disabled line when there are none.
void fillExampleMenu(QMenu *menu, const std::function<void(const QString &path)> &open);

} // namespace failurespot
