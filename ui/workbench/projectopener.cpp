#include "projectopener.h"

#include "projectprompts.h"
#include "workbenchcontroller.h"
#include "workbenchsession.h"

#include "workbenchsettings.h"

#include "store/storeerror.h"

#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace failurespot {

namespace {

// libpq reads PGPASSWORD or ~/.pgpass; only without both is there anything to ask.
bool libpqHasPassword()
{
    return !qEnvironmentVariableIsEmpty("PGPASSWORD") || QFileInfo::exists(QDir::homePath() + QStringLiteral("/.pgpass"));
}

} // namespace

bool ProjectOpener::openDataset(const QString &path, const QString &databasePath)
{
    return m_controller->open(path, databasePath);
}

bool ProjectOpener::openDatabase(const QString &databasePath)
{
    QStringList missing;
    try {
        for (const RecordedDataset &d : WorkbenchSession::recordedDatasets(databasePath)) {
            if (QFileInfo::exists(d.path))
                return openDataset(d.path, databasePath);
            missing << tr("%1 (labeled from %2)").arg(d.fingerprint, d.path);
        }
    } catch (const StoreError &e) {
        m_prompts->showError(tr("Cannot open the label database"), e.text());
        return false;
    }
    // Labels follow the content, not the path: open your own copy of the rollouts and they
    // attach to it.
    m_prompts->showError(tr("No local dataset for this database"),
                         missing.isEmpty()
                             ? tr("%1 holds no dataset yet: open a rollout file with File > Open.").arg(databasePath)
                             : tr("None of the datasets in %1 is at its recorded path on this machine:\n%2\n\nOpen your copy "
                                  "of the rollouts with File > Open after connecting; its labels are found by content.")
                                   .arg(databasePath, missing.join(QLatin1Char('\n'))));
    return false;
}

bool ProjectOpener::connectToTeamDatabase()
{
    const std::optional<QString> answer = m_prompts->askDatabaseUrl(WorkbenchSettings::teamDatabase().get());
    const QString url = answer ? answer->trimmed() : QString();
    if (url.isEmpty())
        return false;
    if (!libpqHasPassword()) {
        const std::optional<QString> password = m_prompts->askPassword();
        if (!password)
            return false;
        if (!password->isEmpty())
            qputenv("PGPASSWORD", password->toUtf8());
    }
    const bool opened = m_controller->session() ? openDataset(m_controller->session()->datasetPath(), url) : openDatabase(url);
    if (opened)
        WorkbenchSettings::teamDatabase().set(url);
    return opened;
}

} // namespace failurespot
