#include "workbenchtestdata.h"

#include "actionregistry.h"
#include "annotationpanel.h"
#include "annotationcontroller.h"
#include "modelpanel.h"
#include "modetable.h"
#include "playbackcontroller.h"
#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"
#include "welcomepage.h"
#include "workbenchactions.h"

#include "workbenchtext.h"

#include "data/rolloutdataset.h"
#include "store/labelstore.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QUrl>

#include <algorithm>

using namespace failurespot;
using namespace failurespot::testing;

// The window around the loop: the first-run page, drag and drop, recent files, the inspection
// mode over every trajectory, the model panel, and the delayed mark during playback.
class TestWorkbenchWindow : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

    static bool showsWelcome(WorkbenchWindow &window)
    {
        auto *pages = qobject_cast<QStackedWidget *>(window.centralWidget());
        return pages && qobject_cast<WelcomePage *>(pages->currentWidget()) != nullptr;
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("window"));
        // The example's labels go to the user's data folder: a folder of this run's own, so a
        // database left by another build (a newer schema, say) never decides the result.
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("xdg-data")).toUtf8());
        m_path = simulate(m_dir, 2, 12);
    }

    void firstRunExplainsThenADropOpens()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(showsWelcome(window));
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(m_path)});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&window, &drop);
        QVERIFY(window.controller()->isOpen());
        QVERIFY(!showsWelcome(window));
        QCOMPARE(WorkbenchSettings::recentFiles().value(0), QFileInfo(m_path).absoluteFilePath());
        // The first trajectory is on screen before any model exists.
        QTRY_VERIFY(window.controller()->currentTrajectory() >= 0);
        QTRY_VERIFY_WITH_TIMEOUT(window.isReady(), 60000);
    }

    void inspectionListsEveryTrajectoryAndFiltersByOutcome()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path));
        WorkbenchSession *s = window.controller()->session();
        QueueFilterProxy *proxy = window.queuePanel()->proxy();
        QCOMPARE(proxy->rowCount(), s->dataset()->size()); // every trajectory is in the queue
        window.actions()->action(actions::viewInspection)->setChecked(true);
        QCOMPARE(proxy->rowCount(), s->dataset()->size());
        // Filter by one detection outcome: every row shown has it, and the counts add up.
        int total = 0;
        for (DetectionOutcome o : {DetectionOutcome::CorrectSilence, DetectionOutcome::FalseAlarm, DetectionOutcome::MissedFailure,
                                   DetectionOutcome::EarlyOnset, DetectionOutcome::LateOnset, DetectionOutcome::OnTime,
                                   DetectionOutcome::Unknown}) {
            proxy->setDetectionFilter(o);
            for (int row = 0; row < proxy->rowCount(); ++row)
                QCOMPARE(DetectionOutcome(proxy->index(row, 0).data(QueueModel::DetectionRole).toInt()), o);
            total += proxy->rowCount();
        }
        QCOMPARE(total, s->dataset()->size());
        proxy->setDetectionFilter(std::nullopt);
        // An audit trajectory is in the queue like any other, marked as audit.
        QVERIFY(!s->audit().members.empty());
        const int audit = s->audit().members.front();
        QVERIFY(window.showTrajectory(s->dataset()->trajectory(audit).key));
        QCOMPARE(window.controller()->currentTrajectory(), audit);
        QueueModel *model = window.controller()->queueModel();
        QVERIFY(model->row(model->rowOfIndex(audit)).audit);
        QCOMPARE(model->index(model->rowOfIndex(audit), QueueModel::AuditColumn).data(Qt::ToolTipRole).toString(),
                 QStringLiteral("audit: drawn at random, never trained on, measures the detector"));
    }

    void untaggedFailureShowsTheSuggestedMode()
    {
        WorkbenchWindow window;
        showActive(window);
        // Enough audit successes for a band, so the per-mode table has alarms to count.
        QVERIFY(openAndWait(window, simulate(m_dir, 3, 24), m_dir.filePath(QStringLiteral("suggest.db"))));
        WorkbenchController *c = window.controller();
        const int failed = firstInQueue(*c->session(), false);
        QVERIFY(failed >= 0);
        window.queuePanel()->selectTrajectory(failed);
        const QString suggestion = c->annotation()->modeSuggestion();
        QVERIFY2(failureModeNames().contains(suggestion), qPrintable(suggestion));
        QCOMPARE(suggestion, c->session()->model()->suggestedMode[size_t(failed)]);
        // G takes it; a success has none to take.
        window.actions()->action(actions::labelOutcomeFailure)->trigger();
        window.actions()->action(actions::labelAcceptMode)->trigger();
        const QString key = c->session()->dataset()->trajectory(failed).key;
        QCOMPARE(LabelStore(c->session()->databasePath()).find(c->session()->fingerprint(), key, QStringLiteral("tester"))->failureMode, suggestion);
        for (int i : c->session()->audit().others)
            if (c->session()->dataset()->trajectory(i).success) {
                window.queuePanel()->selectTrajectory(i);
                QVERIFY(c->annotation()->modeSuggestion().isEmpty());
                break;
            }
        // Inspection mode shows the per-mode table and filters by mode.
        window.actions()->action(actions::viewInspection)->setChecked(true);
        QVERIFY(window.modeTable()->isVisible());
        QVERIFY(window.modeTable()->table()->rowCount() > 0);
        window.queuePanel()->proxy()->setModeFilter(suggestion);
        QVERIFY(window.queuePanel()->proxy()->rowCount() > 0);
        for (int row = 0; row < window.queuePanel()->proxy()->rowCount(); ++row)
            QVERIFY(window.queuePanel()->proxy()->index(row, QueueModel::ModeColumn).data(QueueModel::SortRole).toString() == suggestion);
    }

    void anotherAnnotatorShowsUpInPlaceAndIsSkipped()
    {
        WorkbenchWindow window;
        showActive(window);
        const QString db = m_dir.filePath(QStringLiteral("team.db"));
        QVERIFY(openAndWait(window, m_path, db));
        WorkbenchController *c = window.controller();
        WorkbenchSession *s = c->session();
        const int current = c->currentTrajectory();
        // Another annotator, in another process as far as the window knows: a second store.
        LabelStore other(db);
        const int theirs = firstInQueue(*s, false) == current ? s->audit().others.back() : firstInQueue(*s, false);
        const TrajectoryInfo &t = s->dataset()->trajectory(theirs);
        other.save(labelBy(*s, theirs, QStringLiteral("alice"), t.success ? Outcome::CleanSuccess : Outcome::Failure,
                           t.success ? -1 : 0));
        QueueModel *model = c->queueModel();
        QTRY_COMPARE_WITH_TIMEOUT(model->row(model->rowOfIndex(theirs)).annotator, QStringLiteral("alice"), 10000);
        QCOMPARE(model->row(model->rowOfIndex(theirs)).status, AnnotationStatus::Labeled);
        QCOMPARE(c->currentTrajectory(), current);
        // A trajectory bob holds is not handed out; the next free one is, and is leased to us.
        QStringList ranked;
        for (int i : s->audit().others)
            ranked << s->dataset()->trajectory(i).key;
        const ClaimResult held = other.claim(s->fingerprint(), ranked.first(), QStringLiteral("bob"));
        const int next = c->nextToLabel(ranked);
        QVERIFY(next >= 0);
        if (held.granted)
            QVERIFY(s->dataset()->trajectory(next).key != ranked.first());
        const ClaimResult mine = other.claim(s->fingerprint(), s->dataset()->trajectory(next).key, QStringLiteral("carol"));
        QVERIFY(!mine.granted || mine.capacity == 2); // ours, unless it is in the agreement overlap
    }

    void reviewModeRanksFlagsAndDisagreementsFirst()
    {
        WorkbenchWindow window;
        showActive(window);
        const QString db = m_dir.filePath(QStringLiteral("review.db"));
        QVERIFY(openAndWait(window, m_path, db));
        WorkbenchController *c = window.controller();
        WorkbenchSession *s = c->session();
        std::vector<int> failures;
        for (int i : s->audit().others)
            if (!s->dataset()->trajectory(i).success)
                failures.push_back(i);
        QVERIFY(failures.size() >= 2);
        // Two annotators disagree on one failure's onset by far more than 5 timestamps.
        LabelStore other(db);
        other.save(labelBy(*s, failures[0], QStringLiteral("alice"), Outcome::Failure, 1));
        other.save(labelBy(*s, failures[0], QStringLiteral("bob"), Outcome::Failure, 20));
        // This annotator flags a finished label of another failure for review.
        window.queuePanel()->selectTrajectory(failures[1]);
        window.actions()->action(actions::labelOutcomeFailure)->trigger();
        window.actions()->action(actions::labelMarkDev)->trigger();
        window.actions()->action(actions::labelNeedsReview)->trigger();
        const QString flagged = s->dataset()->trajectory(failures[1]).key;
        QCOMPARE(LabelStore(s->databasePath()).find(s->fingerprint(), flagged, QStringLiteral("tester"))->status, AnnotationStatus::NeedsReview);
        window.actions()->action(actions::viewReview)->setChecked(true);
        QueueFilterProxy *proxy = window.queuePanel()->proxy();
        QCOMPARE(proxy->index(0, 0).data(QueueModel::IndexRole).toInt(), failures[1]); // the flag first
        QCOMPARE(proxy->index(1, 0).data(QueueModel::IndexRole).toInt(), failures[0]); // then the dispute
        const QString everyone = describeLabels(s->labelsOfEveryone(failures[0]));
        QVERIFY2(everyone.contains(QStringLiteral("alice: failure, t_dev 1")) && everyone.contains(QStringLiteral("bob: failure, t_dev 20")),
                 qPrintable(everyone));
        window.actions()->action(actions::viewReview)->setChecked(false);
        QVERIFY(proxy->index(0, QueueModel::RankColumn).data(QueueModel::SortRole).toInt() == 1);
    }

    void databaseWithoutTheLocalFileNamesTheFingerprint()
    {
        const QString copy = m_dir.filePath(QStringLiteral("elsewhere.h5"));
        QVERIFY(QFile::copy(m_path, copy));
        const QString db = m_dir.filePath(QStringLiteral("moved.db"));
        QString fingerprint;
        {
            WorkbenchWindow first;
            QVERIFY(first.openDataset(copy, db));
            fingerprint = first.controller()->session()->fingerprint();
        }
        QVERIFY(QFile::remove(copy));
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(!window.openDatabase(db));
        QMessageBox *box = nullptr;
        QTRY_VERIFY((box = window.findChild<QMessageBox *>(QStringLiteral("errorDialog"))) != nullptr);
        QVERIFY2(box->text().contains(fingerprint) && box->text().contains(QStringLiteral("elsewhere.h5")), qPrintable(box->text()));
        // Opening a copy at another path finds its labels by content.
        QVERIFY(window.openDataset(m_path, db));
        QCOMPARE(window.controller()->session()->fingerprint(), fingerprint);
    }

    void modelPanelListsTheVersion()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path, m_dir.filePath(QStringLiteral("versions.db"))));
        QTRY_COMPARE(window.modelPanel()->versionTable()->rowCount(), 1);
    }

    // File > Open example lists the real data and opens it with its labels in the user's data
    // folder, never next to the shared files.
    void openExampleOpensRealDataWithLabelsElsewhere()
    {
        const QString shared = QStringLiteral(FS_SHARED_DATA_DIR);
        if (!QFileInfo(shared + QStringLiteral("/pi0-libero10")).isDir())
            QSKIP(qPrintable(QStringLiteral("no shared data at %1").arg(shared)));
        qputenv("FAILURESPOT_EXAMPLES", shared.toUtf8());
        WorkbenchWindow window;
        showActive(window);
        auto *menu = window.findChild<QMenu *>(QStringLiteral("exampleMenu"));
        QVERIFY(menu);
        QAction *pi0 = nullptr;
        QStringList titles;
        for (QAction *a : menu->actions()) {
            titles << a->text();
            if (a->text().startsWith(QStringLiteral("pi0 on LIBERO-10")))
                pi0 = a;
        }
        QVERIFY2(pi0, qPrintable(titles.join(QStringLiteral(", "))));
        QVERIFY(titles.contains(QStringLiteral("pi0.5 on RoboCasa (real hidden states)")));
        pi0->trigger();
        // Training on the 500 real trajectories: 60 s, times FS_TEST_TIME_FACTOR under a sanitizer.
        const int readyMs = 60000 * testTimeFactor();
        QVERIFY(QTest::qWaitFor([&] { return window.isReady(); }, readyMs));
        const QString db = window.controller()->session()->databasePath();
        QVERIFY2(db.startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)), qPrintable(db));
        QVERIFY(!QFileInfo::exists(shared + QStringLiteral("/pi0-libero10.labels.db")));
        QCOMPARE(window.controller()->session()->dataset()->size(), 500);
        qunsetenv("FAILURESPOT_EXAMPLES");
    }

    void delayedMarkGoesBackTheReactionTime()
    {
        WorkbenchSettings::delayedMark().set(true);
        WorkbenchSettings::reactionTimeMs().set(500);
        WorkbenchSettings::framesPerSecond().set(20.0);
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path, m_dir.filePath(QStringLiteral("delayed.db"))));
        WorkbenchController *c = window.controller();
        PlaybackController *p = c->playback();
        p->seek(60);
        QCOMPARE(c->markTimestamp(), c->timeAxis().timestampOfFrame(60)); // paused: no delay
        p->play();
        QTRY_VERIFY(p->frame() > 70);
        const int frame = p->frame();
        // 500 ms at 20 fps and 1x speed is 10 frames earlier.
        QCOMPARE(c->markTimestamp(), c->timeAxis().timestampOfFrame(frame - 10));
        p->pause();
        WorkbenchSettings::delayedMark().set(false);
    }
};

QTEST_MAIN(TestWorkbenchWindow)
#include "tst_workbenchwindow.moc"
