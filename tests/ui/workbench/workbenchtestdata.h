#pragma once

// Shared by the workbench tests: isolated settings and small simulated datasets.

#include "workbenchsettings.h"
#include "workbenchwindow.h"
#include "workbenchsession.h"
#include "workbenchcontroller.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QApplication>
#include <QFile>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <memory>

namespace failurespot::testing {

// Sessions on one simulated file, each with a label database of its own (labels1.db,
// labels2.db, ...), so a test function never sees another's labels.
class FreshSessions
{
public:
    FreshSessions(const QTemporaryDir &dir, const QString &prefix) : m_dir(dir), m_prefix(prefix) {}

    std::unique_ptr<WorkbenchSession> open(const QString &path)
    {
        const QString database = m_dir.filePath(QStringLiteral("%1%2.db").arg(m_prefix).arg(++m_serial));
        return std::make_unique<WorkbenchSession>(path, QStringLiteral("tester"), database);
    }

private:
    const QTemporaryDir &m_dir;
    QString m_prefix;
    int m_serial = 0;
};

// Test mode keeps the real user's settings untouched; each test starts from defaults.
inline void useTestSettings(const QString &name)
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FailureSpotTests"));
    QCoreApplication::setApplicationName(name);
    QSettings().clear();
    WorkbenchSettings::annotatorName().set(QStringLiteral("tester"));
    WorkbenchSettings::autoRetrain().set(false);
}

inline QString simulate(const QTemporaryDir &dir, int tasks, int rollouts, int featureDim = 16, int frameSize = 32)
{
    SimulationOptions o;
    o.tasks = tasks;
    o.rolloutsPerTask = rollouts;
    o.featureDim = featureDim;
    o.frameSize = frameSize;
    o.threads = 0;
    const QString path = dir.filePath(QStringLiteral("rollouts-%1x%2-f%3.h5").arg(tasks).arg(rollouts).arg(featureDim));
    RolloutSimulator(o).write(path);
    return path;
}

inline void showActive(WorkbenchWindow &window)
{
    window.show();
    QApplication::setActiveWindow(&window);
    QVERIFY(QTest::qWaitForWindowActive(&window));
}

// The first non-audit trajectory (one whose label trains) recorded as a success (or as a
// failure), -1 when none.
inline int firstInQueue(const WorkbenchSession &session, bool success)
{
    for (int i : session.audit().others)
        if (session.dataset()->trajectory(i).success == success)
            return i;
    return -1;
}

// Opens a dataset (with its label database, default next to it) and waits until the window is
// ready: a model ranks the queue and the first trajectory is on screen.
// How much slower than Release this tree runs: FS_TEST_TIME_FACTOR of a sanitized tree
// (cmake/FsSanitizers.cmake), 1 otherwise. The suites' own waits and budgets are multiplied by it.
inline int testTimeFactor()
{
    return std::max(1, qEnvironmentVariableIntValue("FS_TEST_TIME_FACTOR"));
}

inline bool openAndWait(WorkbenchWindow &window, const QString &path, const QString &database = {})
{
    // 60 s in Release (ThreadSanitizer's first model came later than that on a loaded machine).
    return window.openDataset(path, database) && QTest::qWaitFor([&] { return window.isReady(); }, 60000 * testTimeFactor());
}

// A finished label of trajectory `index` by another annotator, as their own tool would save it.
inline Annotation labelBy(const WorkbenchSession &session, int index, const QString &annotator, Outcome outcome, int tDev)
{
    Annotation a;
    a.dataset = session.fingerprint();
    a.trajectory = session.dataset()->trajectory(index).key;
    a.annotator = annotator;
    a.outcome = outcome;
    a.tDev = tDev;
    a.status = AnnotationStatus::Labeled;
    return a;
}

// The simulator's ground truth of a trajectory as a finished label, as an annotator would save it.
inline Annotation groundTruthLabel(const TrajectoryInfo &t)
{
    Annotation a;
    a.trajectory = t.key;
    a.status = AnnotationStatus::Labeled;
    a.outcome = !t.success ? Outcome::Failure : t.gtTDev >= 0 ? Outcome::Recovered : Outcome::CleanSuccess;
    a.tDev = *a.outcome == Outcome::CleanSuccess ? -1 : std::max(0, t.gtTDev);
    a.tRec = *a.outcome == Outcome::Recovered ? std::max(a.tDev + 1, t.gtTRec) : -1;
    return a;
}

// A file that is no label database (4 KiB of 'x'), for the errors of opening one.
inline QString writeNonDatabase(const QTemporaryDir &dir, const QString &name)
{
    const QString path = dir.filePath(name);
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(QByteArray(4096, 'x'));
    return path;
}

// Another writer holding a SQLite label database in an exclusive transaction (as a second
// annotator's tool might) until it goes out of scope: every write of the workbench meanwhile is
// refused as busy.
struct DatabaseLocker
{
    explicit DatabaseLocker(const QString &path)
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        db.setDatabaseName(path);
        QVERIFY(db.open());
        QVERIFY(QSqlQuery(db).exec(QStringLiteral("BEGIN EXCLUSIVE")));
    }
    ~DatabaseLocker()
    {
        {
            QSqlDatabase db = QSqlDatabase::database(QStringLiteral("locker"));
            QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
            db.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    }
};

// Sends a key to whatever has the focus, as a keyboard would.
inline void press(WorkbenchWindow &window, Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    QWidget *target = QApplication::focusWidget() ? QApplication::focusWidget() : &window;
    QTest::keyClick(target, key, modifiers);
}

} // namespace failurespot::testing
