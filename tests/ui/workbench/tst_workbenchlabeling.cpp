#include "workbenchtestdata.h"

#include "annotationpanel.h"
#include "modesdialog.h"
#include "playbackcontroller.h"
#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"

#include "data/rolloutdataset.h"
#include "store/labelstore.h"

#include <QComboBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QTableView>

using namespace failurespot;
using namespace failurespot::testing;

// The annotator's path through the window, by keyboard only: the label the store holds is
// exactly the one the keys made, and undo walks the store back step by step.
class TestWorkbenchLabeling : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("labeling"));
        m_path = simulate(m_dir, 2, 12);
    }

    void keysMakeTheStoredLabelAndUndoRestoresIt()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(window.openDataset(m_path));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr, 60000);
        QueuePanel *queue = window.queuePanel();
        // The top of the ranked queue is selected once the model is there.
        QTRY_VERIFY(queue->currentTrajectory() >= 0);
        const int top = queue->proxy()->index(0, 0).data(QueueModel::IndexRole).toInt();
        QCOMPARE(queue->currentTrajectory(), top);
        QCOMPARE(c->currentTrajectory(), top);
        queue->view()->setFocus();

        const TrajectoryInfo info = c->session()->dataset()->trajectory(top);
        LabelStore store(c->session()->databasePath());
        const QString fp = c->session()->fingerprint();
        std::vector<std::optional<Annotation>> states{store.find(fp, info.key, QStringLiteral("tester"))};
        auto record = [&] { states.push_back(store.find(fp, info.key, QStringLiteral("tester"))); };

        for (int k = 0; k < 3; ++k)
            press(window, Qt::Key_Right, Qt::ShiftModifier);
        press(window, Qt::Key_Right);
        press(window, Qt::Key_Right);
        QCOMPARE(c->playback()->frame(), 32);
        const int tDev = c->timeAxis().timestampOfFrame(32);
        QVERIFY(tDev > 0);
        press(window, Qt::Key_D);
        record();
        int tRec = -1;
        if (info.success) {
            press(window, Qt::Key_2);
            record();
            press(window, Qt::Key_Right, Qt::ShiftModifier);
            press(window, Qt::Key_Right, Qt::ShiftModifier);
            tRec = c->timeAxis().timestampOfFrame(52);
            QVERIFY(tRec > tDev);
            press(window, Qt::Key_R);
            record();
        } else {
            press(window, Qt::Key_3);
            record();
        }
        press(window, Qt::Key_Return);

        const std::optional<Annotation> stored = store.find(fp, info.key, QStringLiteral("tester"));
        QVERIFY(stored.has_value());
        QCOMPARE(stored->tDev, tDev);
        QCOMPARE(stored->tRec, tRec);
        QCOMPARE(*stored->outcome, info.success ? Outcome::Recovered : Outcome::Failure);
        QCOMPARE(stored->status, AnnotationStatus::Labeled);
        QVERIFY(stored->secondsSpent > 0.0);
        // Enter moved on to the next unlabeled trajectory.
        QVERIFY(c->currentTrajectory() != top);

        // Undo brings the labeled trajectory back and the store to each earlier state.
        for (size_t back = states.size() - 1; back-- > 0;) {
            press(window, Qt::Key_Z, Qt::ControlModifier);
            QCOMPARE(c->currentTrajectory(), top);
            const std::optional<Annotation> now = store.find(fp, info.key, QStringLiteral("tester"));
            QCOMPARE(now.has_value(), states[back].has_value());
            if (now)
                QVERIFY(now->sameLabel(*states[back]));
        }
        press(window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(store.find(fp, info.key, QStringLiteral("tester"))->sameLabel(*states[1]));
    }

    void modeKeysTagTheFailure()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(window.openDataset(m_path, m_dir.filePath(QStringLiteral("modes.db"))));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr && c->currentTrajectory() >= 0, 60000);
        // A failed rollout, so every mode is allowed.
        const int failed = firstInQueue(*c->session(), false);
        QVERIFY(failed >= 0);
        window.queuePanel()->selectTrajectory(failed);
        window.queuePanel()->view()->setFocus();
        press(window, Qt::Key_End);
        press(window, Qt::Key_D);
        press(window, Qt::Key_F); // repeated-grasp
        press(window, Qt::Key_F); // stagnation
        const QString key = c->session()->dataset()->trajectory(failed).key;
        auto stored = [&] { return LabelStore(c->session()->databasePath()).find(c->session()->fingerprint(), key, QStringLiteral("tester")); };
        QCOMPARE(stored()->failureMode, QStringLiteral("stagnation"));
        QCOMPARE(stored()->status, AnnotationStatus::Labeled);
        for (int k = 0; k < 4; ++k) // swinging, drop, other, none
            press(window, Qt::Key_F);
        QVERIFY(stored()->failureMode.isEmpty());
        // The panel's Mark button is the same command as D.
        press(window, Qt::Key_Home);
        Q_EMIT window.annotationPanel()->markDevRequested();
        QCOMPARE(stored()->tDev, 0);
    }

    // F cycles the database's active modes: one added from the workbench's Modes dialog, one
    // added by another client (live update), none retired; the combo offers the same.
    void modeKeysFollowTheDatabaseTaxonomy()
    {
        WorkbenchWindow window;
        showActive(window);
        const QString db = m_dir.filePath(QStringLiteral("taxonomy.db"));
        QVERIFY(window.openDataset(m_path, db));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr && c->currentTrajectory() >= 0, 60000);
        ModesDialog dialog(c->taxonomy(), [c](const ModeChange &change) { return c->changeMode(change); });
        connect(c, &WorkbenchController::taxonomyChanged, &dialog, &ModesDialog::setTaxonomy);
        QVERIFY(dialog.request({ModeChange::Add, QStringLiteral("object-slip"), QStringLiteral("object slip"), QString()}));
        QVERIFY(dialog.request({ModeChange::Retire, QStringLiteral("stagnation"), QString(), QString()}));
        QVERIFY(!dialog.request({ModeChange::Add, QStringLiteral("slip"), QStringLiteral("Object_Slip"), QString()})); // matches
        QCOMPARE(dialog.table()->rowCount(), 6);
        QCOMPARE(dialog.table()->item(1, 3)->text(), QStringLiteral("retired"));
        LabelStore other(db);
        other.addMode({QStringLiteral("collision"), QStringLiteral("collision"), QString(), 0, false}, QStringLiteral("lead"));
        QTRY_VERIFY_WITH_TIMEOUT(c->taxonomy().find(QStringLiteral("collision")), 10000);
        QCOMPARE(dialog.table()->rowCount(), 7);

        auto *combo = window.annotationPanel()->findChild<QComboBox *>();
        QVERIFY(combo);
        QVERIFY(combo->findData(QStringLiteral("object-slip")) > 0);
        QCOMPARE(combo->findData(QStringLiteral("stagnation")), -1);

        const int failed = firstInQueue(*c->session(), false);
        window.queuePanel()->selectTrajectory(failed);
        window.queuePanel()->view()->setFocus();
        press(window, Qt::Key_End);
        press(window, Qt::Key_D);
        const QString key = c->session()->dataset()->trajectory(failed).key;
        QStringList cycle;
        for (int k = 0; k < 7; ++k) {
            press(window, Qt::Key_F);
            const QString mode = LabelStore(c->session()->databasePath()).find(c->session()->fingerprint(), key, QStringLiteral("tester"))->failureMode;
            cycle << (mode.isEmpty() ? QStringLiteral("none") : mode);
        }
        QCOMPARE(cycle, (QStringList{QStringLiteral("repeated-grasp"), QStringLiteral("swinging"), QStringLiteral("drop"), QStringLiteral("other"),
                                     QStringLiteral("object-slip"), QStringLiteral("collision"), QStringLiteral("none")}));
    }

    void bareKeysTypeIntoTheNote()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(window.openDataset(m_path, m_dir.filePath(QStringLiteral("notes.db"))));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr && c->currentTrajectory() >= 0, 60000);
        window.queuePanel()->view()->setFocus();
        const int current = c->currentTrajectory();
        const QString key = c->session()->dataset()->trajectory(current).key;
        press(window, Qt::Key_N);
        QLineEdit *note = window.annotationPanel()->noteEdit();
        QTRY_VERIFY(note->hasFocus());
        QTest::keyClicks(note, QStringLiteral("d r 3"));
        QCOMPARE(note->text(), QStringLiteral("d r 3"));
        press(window, Qt::Key_Return); // saves the note; the label is incomplete, so we stay
        const std::optional<Annotation> stored = LabelStore(c->session()->databasePath()).find(c->session()->fingerprint(), key, QStringLiteral("tester"));
        QVERIFY(stored.has_value());
        QCOMPARE(stored->note, QStringLiteral("d r 3"));
        QCOMPARE(stored->tDev, -1); // D typed into the note marked nothing
        QVERIFY(!stored->outcome.has_value());
        QCOMPARE(c->currentTrajectory(), current);
    }
};

QTEST_MAIN(TestWorkbenchLabeling)
#include "tst_workbenchlabeling.moc"
