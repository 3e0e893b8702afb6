#pragma once

#include <QCoreApplication>
#include <QString>

namespace failurespot {

class ProjectPrompts;
class WorkbenchController;

// Opening a project: a rollout file or folder with its label database, a label database alone
// (the dataset it holds whose file is on this machine), or the team's server database. Asks
// and tells through ProjectPrompts; the opening itself is WorkbenchController::open.
class ProjectOpener
{
    Q_DECLARE_TR_FUNCTIONS(ProjectOpener)

public:
    ProjectOpener(WorkbenchController *controller, ProjectPrompts *prompts) : m_controller(controller), m_prompts(prompts) {}

    // False when the data cannot be opened (the controller reports why).
    bool openDataset(const QString &path, const QString &databasePath = {});
    // Opens a label database without a dataset: the first dataset it holds whose file is on this
    // machine; otherwise an error naming the fingerprints whose files are not (or that it is empty).
    bool openDatabase(const QString &databasePath);
    // Asks for a postgresql:// URL (suggesting the last one) and, when libpq has no password
    // (no PGPASSWORD, no ~/.pgpass), a password kept only in this process's environment, never
    // in the settings or on disk; then reopens the current dataset with its labels there (or,
    // with none open, opens the database). The URL is remembered once it opened.
    bool connectToTeamDatabase();

private:
    WorkbenchController *m_controller;
    ProjectPrompts *m_prompts;
};

} // namespace failurespot
