#pragma once

#include <QMainWindow>

class QLabel;
class QMenu;
class QProgressBar;
class QSplitter;
class QStackedWidget;
class QTabWidget;

namespace failurespot {

struct Annotation;
class ActionRegistry;
class AnnotationPanel;
class FeaturesPanel;
class ModelPanel;
class ModeTable;
class QueuePanel;
class ScorePanel;
class VideoPanel;
class WelcomePage;
class WorkbenchController;

// The annotation workbench. Hosts the panels and wires them to the controller and the action
// registry; the work itself happens in WorkbenchController and the classes it owns.
class WorkbenchWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit WorkbenchWindow(QWidget *parent = nullptr);
    ~WorkbenchWindow() override;

    // Returns false (and shows the error dialog) when the data cannot be opened.
    bool openDataset(const QString &path, const QString &databasePath = {});
    // Opens a label database without a dataset: the dataset it holds whose file is on this
    // machine, or a message naming the fingerprints whose files are not.
    bool openDatabase(const QString &databasePath);

    WorkbenchController *controller() const { return m_controller; }
    ActionRegistry *actions() const { return m_actions; }
    QueuePanel *queuePanel() const { return m_queue; }
    VideoPanel *videoPanel() const { return m_video; }
    ScorePanel *scorePanel() const { return m_score; }
    FeaturesPanel *featuresPanel() const { return m_features; }
    AnnotationPanel *annotationPanel() const { return m_annotation; }
    ModelPanel *modelPanel() const { return m_model; }
    ModeTable *modeTable() const { return m_modeTable; }
    // A model has ranked the queue, a trajectory is selected, its curves are drawn and its
    // first frame (when it has frames) is on screen: what --screenshot waits for.
    // "queue ranked: 56 trajectories, version 1: weak pretraining on 0 labels" or
    // "no detector: <reason>" once ready; "not ready" before.
    QString readinessSummary() const;
    bool isReady() const;

    // What the File, Edit, View and Help actions do (bound in workbenchbindings.cpp).
    void chooseFile();
    void chooseFolder();
    // Asks for a postgresql:// URL (and, when libpq has none, a password kept only in this
    // process's environment) and reopens the current dataset with its labels there.
    void connectToTeamDatabase();
    void showPreferences();
    void showShortcuts();
    void setInspectionMode(bool on);
    // Shows a trajectory by key (false when the open dataset has none of that name).
    bool showTrajectory(const QString &key);
    void showModelTab();
    // View > Features view: the panel beside (or, without frames, instead of) the video, and
    // the fit of the open dataset's components, started the first time it is shown.
    void setFeaturesViewShown(bool on);

Q_SIGNALS:
    void ready();

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void buildPanels();
    void buildMenus();
    void connectController();
    void restoreLayout();
    void saveLayout();
    void askAboutConflict(int index, const failurespot::Annotation &mine, const QString &theirs);
    void showError(const QString &title, const QString &text);
    void refreshRecentMenu();
    void refreshModelPanel();
    void checkReady();

    ActionRegistry *m_actions;
    WorkbenchController *m_controller;
    QStackedWidget *m_pages = nullptr;
    WelcomePage *m_welcome = nullptr;
    QSplitter *m_columns = nullptr;
    QSplitter *m_centre = nullptr;
    QSplitter *m_media = nullptr; // the video and the features view, above the score chart
    QTabWidget *m_side = nullptr;
    QueuePanel *m_queue = nullptr;
    ModelPanel *m_model = nullptr;
    ModeTable *m_modeTable = nullptr;
    QSplitter *m_queueColumn = nullptr;
    VideoPanel *m_video = nullptr;
    ScorePanel *m_score = nullptr;
    FeaturesPanel *m_features = nullptr;
    AnnotationPanel *m_annotation = nullptr;
    QMenu *m_recentMenu = nullptr;
    QLabel *m_trainingLabel = nullptr;
    QProgressBar *m_trainingProgress = nullptr;
    bool m_framePainted = false;
    bool m_readyEmitted = false;
    bool m_followTop = false; // select the queue's top when the first model arrives
};

} // namespace failurespot
