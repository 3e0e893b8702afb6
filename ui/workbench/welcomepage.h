#pragma once

#include <QWidget>

class QListWidget;

namespace failurespot {

// What a first run shows: what the workbench does, how to start, and the recent projects.
class WelcomePage : public QWidget
{
    Q_OBJECT

public:
    explicit WelcomePage(QWidget *parent = nullptr);
    void setRecentFiles(const QStringList &paths);

Q_SIGNALS:
    void openFileRequested();
    void openFolderRequested();
    void recentFileChosen(const QString &path);

private:
    QListWidget *m_recent;
};

} // namespace failurespot
