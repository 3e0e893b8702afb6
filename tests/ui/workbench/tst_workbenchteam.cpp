#include "workbenchtestdata.h"

#include "actionregistry.h"
#include "annotationpanel.h"
#include "queuemodel.h"
#include "annotationcontroller.h"
#include "pendingedits.h"
#include "queuepanel.h"
#include "workbenchactions.h"

#include "pgtestserver.h"

#include "data/rolloutdataset.h"
#include "store/labelchangenotifier.h"
#include "store/labelstore.h"
#include "store/storeerror.h"
#include "store/workassignment.h"

#include <QAbstractButton>
#include <QAction>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QDir>
#include <QTableView>

using namespace failurespot;
using namespace failurespot::testing;

// The workbench on a real PostgreSQL server (a throwaway one, as the store's tests use): keys
// label into the team database, another annotator's save shows up in place by NOTIFY, and the
// next trajectory handed out is one nobody else holds.
class TestWorkbenchTeam : public QObject
{

    Q_OBJECT

    static void closeDialogs(WorkbenchWindow &window)
    {
        for (QMessageBox *box : window.findChildren<QMessageBox *>())
            if (box->objectName() == QLatin1String("errorDialog"))
                box->done(0);
        QCoreApplication::processEvents();
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<PgTestServer> m_server;

    // Opens the dataset on a new server database, shows the first failed queue trajectory and
    // marks it a failure while the server is down (kept, shown, not lost); the server is back
    // when this returns. Retries every `retryMs`.
    // A new database `name` on the server in which `login` (created afresh) holds `role`; its
    // URL as the server's superuser (an admin), empty on failure (m_server->error() says why).
    QString databaseWithLogin(const QString &name, const QString &login, TeamRole role)
    {
        const QString url = m_server->createDatabase(name);
        if (url.isEmpty() || !m_server->execute(QStringLiteral("postgres"), {QStringLiteral("DROP ROLE IF EXISTS %1").arg(login),
                                                                            QStringLiteral("CREATE ROLE %1 LOGIN").arg(login)}))
            return {};
        LabelStore(url).grantRole(login, role);
        return url;
    }

    // Where labelDuringAnOutage labelled: the database, the trajectory and its key.
    struct Outage
    {
        QString url;
        int index = -1;
        QString key;
    };

    void labelDuringAnOutage(WorkbenchWindow &window, const QString &database, int retryMs, Outage &outage)
    {
        outage.url = m_server->createDatabase(database);
        QVERIFY2(!outage.url.isEmpty(), qPrintable(m_server->error()));
        showActive(window);
        QVERIFY(openAndWait(window, m_path, outage.url));
        WorkbenchController *c = window.controller();
        c->pendingEdits()->setRetryInterval(retryMs);
        outage.index = firstInQueue(*c->session(), false);
        outage.key = c->session()->dataset()->trajectory(outage.index).key;
        window.queuePanel()->selectTrajectory(outage.index);
        QVERIFY2(m_server->stop(), qPrintable(m_server->error()));
        c->annotation()->setOutcome(Outcome::Failure);
        QCOMPARE(c->pendingEdits()->count(), 1);
        QCOMPARE(*c->annotation()->current().outcome, Outcome::Failure);
        closeDialogs(window);
        QVERIFY2(m_server->start(), qPrintable(m_server->error()));
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("team"));
        FS_START_PG_TEST_SERVER_OR_SKIP(m_server);
        m_path = simulate(m_dir, 2, 12);
    }

    void labelsGoToTheServerAndOthersShowUp()
    {
        const QString url = m_server->createDatabase(QStringLiteral("workbench"));
        QVERIFY2(!url.isEmpty(), qPrintable(m_server->error()));
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path, url));
        WorkbenchController *c = window.controller();
        WorkbenchSession *s = c->session();
        QVERIFY(s->databasePath().startsWith(QStringLiteral("postgres")));

        // Keys write straight to the server.
        const int failed = firstInQueue(*s, false);
        window.queuePanel()->selectTrajectory(failed);
        window.queuePanel()->view()->setFocus();
        press(window, Qt::Key_End);
        press(window, Qt::Key_D);
        const QString key = s->dataset()->trajectory(failed).key;
        LabelStore other(url);
        const std::optional<Annotation> stored = other.find(s->fingerprint(), key, QStringLiteral("tester"));
        QVERIFY(stored.has_value());
        QCOMPARE(*stored->outcome, Outcome::Failure);

        // Alice's save reaches the open window without polling the tables.
        const int theirs = firstInQueue(*s, true);
        other.save(labelBy(*s, theirs, QStringLiteral("alice"), Outcome::CleanSuccess, -1));
        QueueModel *model = c->queueModel();
        QTRY_COMPARE_WITH_TIMEOUT(model->row(model->rowOfIndex(theirs)).annotator, QStringLiteral("alice"), 10000);
        QCOMPARE(c->currentTrajectory(), failed);

        // Bob holds the first free trajectory; the window hands out another one.
        QStringList ranked;
        for (int i : s->audit().others)
            if (i != failed && i != theirs)
                ranked << s->dataset()->trajectory(i).key;
        QVERIFY(other.claim(s->fingerprint(), ranked.first(), QStringLiteral("bob")).granted ||
                inAgreementOverlap(ranked.first(), other.agreementFraction(s->fingerprint())));
        const int next = c->nextToLabel(ranked);
        QVERIFY(next >= 0);
        if (!inAgreementOverlap(ranked.first(), other.agreementFraction(s->fingerprint())))
            QVERIFY(s->dataset()->trajectory(next).key != ranked.first());
    }

    // The server goes away while the annotator labels: the change is kept, shown, and saved by
    // itself once the server is back (nobody changed the trajectory meanwhile).
    void editDuringAnOutageIsSavedWhenTheServerIsBack()
    {
        WorkbenchWindow window;
        Outage outage;
        labelDuringAnOutage(window, QStringLiteral("outage"), 200, outage);
        if (QTest::currentTestFailed())
            return;
        const QString fingerprint = window.controller()->session()->fingerprint();
        LabelStore other(outage.url);
        QTRY_VERIFY_WITH_TIMEOUT(other.find(fingerprint, outage.key, QStringLiteral("tester")).has_value(), 30000);
        QCOMPARE(*other.find(fingerprint, outage.key, QStringLiteral("tester"))->outcome, Outcome::Failure);
        QCOMPARE(window.controller()->pendingEdits()->count(), 0);
    }

    // Someone else changed the trajectory during the outage: nothing is overwritten; the
    // annotator sees both versions and decides.
    void editThatMetANewerChangeAsksWhichStays()
    {
        WorkbenchWindow window;
        Outage outage;
        labelDuringAnOutage(window, QStringLiteral("conflict"), 3600 * 1000, outage); // the test retries by hand
        if (QTest::currentTestFailed())
            return;
        WorkbenchController *c = window.controller();
        WorkbenchSession *s = c->session();
        const QString &key = outage.key;
        LabelStore other(outage.url);
        try {
            other.save(labelBy(*s, outage.index, QStringLiteral("alice"), Outcome::Failure, 3));
        } catch (const StoreError &e) {
            QFAIL(qPrintable(e.text()));
        }

        QSignalSpy conflicts(c, &WorkbenchController::editConflicted);
        try {
            c->pendingEdits()->retryNow();
        } catch (const StoreError &e) {
            QFAIL(qPrintable(e.text()));
        }
        QCOMPARE(conflicts.count(), 1);
        const QString theirs = conflicts.first().at(2).toString();
        QVERIFY2(theirs.contains(QStringLiteral("alice")) && theirs.contains(QStringLiteral("t_dev 3")), qPrintable(theirs));
        QVERIFY(!other.find(s->fingerprint(), key, QStringLiteral("tester")).has_value());

        QMessageBox *box = nullptr;
        QTRY_VERIFY((box = window.findChild<QMessageBox *>(QStringLiteral("conflictDialog"))) != nullptr);
        QVERIFY(box->text().contains(QStringLiteral("failure")));
        QAbstractButton *mine = nullptr;
        for (QAbstractButton *b : box->buttons())
            if (b->text() == QLatin1String("Save mine"))
                mine = b;
        QVERIFY(mine);
        mine->click();
        QTRY_VERIFY(other.find(s->fingerprint(), key, QStringLiteral("tester")).has_value());
        QCOMPARE(*other.find(s->fingerprint(), key, QStringLiteral("tester"))->outcome, Outcome::Failure);
        QCOMPARE(other.find(s->fingerprint(), key, QStringLiteral("alice"))->tDev, 3); // theirs is untouched
        QCOMPARE(c->pendingEdits()->count(), 0);
    }

    // A server database's location is a URL, not a folder: the model files go to the user's
    // data location, and nothing at all appears in the working directory.
    // Roles on (docs/label-store.md "Roles in team mode"): an annotator login's workbench labels
    // under the login, whatever name it was opened with, and refuses taxonomy edits with a
    // message naming the login and its role before the server would.
    void anAnnotatorLabelsAsItsLoginAndMayNotEditModes()
    {
        const QString url = databaseWithLogin(QStringLiteral("roles"), QStringLiteral("student"), TeamRole::Annotator);
        QVERIFY2(!url.isEmpty(), qPrintable(m_server->error()));
        LabelStore admin(url);
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_path, m_server->urlAs(QStringLiteral("roles"), QStringLiteral("student"))));
        WorkbenchSession *s = window.controller()->session();
        QCOMPARE(s->teamRole().role, TeamRole::Annotator);
        QCOMPARE(s->annotator(), QStringLiteral("student"));
        QVERIFY(s->taxonomyRefusal().contains(QStringLiteral("you (student) are annotator")));
        QVERIFY_THROWS_EXCEPTION(StoreError, s->addMode(QStringLiteral("slip"), QStringLiteral("slipped grasp"), QString()));
        QVERIFY(!admin.taxonomy().find(QStringLiteral("slip")));
        // The window offers neither: greyed out, each saying why.
        QAction *modes = window.actions()->action(actions::labelEditModes);
        QAction *review = window.actions()->action(actions::viewReview);
        QVERIFY(!modes->isEnabled() && !window.annotationPanel()->modesButton()->isEnabled());
        QCOMPARE(window.annotationPanel()->modesButton()->toolTip(), s->taxonomyRefusal());
        QCOMPARE(modes->statusTip(), s->taxonomyRefusal());
        QVERIFY(!review->isEnabled());
        QVERIFY(review->toolTip().contains(QStringLiteral("you (student) are annotator")));
        // Asked anyway (a script, a shortcut that slipped through): refused with the reason.
        QSignalSpy status(window.controller(), &WorkbenchController::statusMessage);
        window.controller()->setReviewMode(true);
        QVERIFY(!s->reviewMode());
        QCOMPARE(status.last().first().toString(), s->reviewRefusal());
        const int failed = firstInQueue(*s, false);
        window.queuePanel()->selectTrajectory(failed);
        window.queuePanel()->view()->setFocus();
        press(window, Qt::Key_End);
        press(window, Qt::Key_D);
        QVERIFY(admin.find(s->fingerprint(), s->dataset()->trajectory(failed).key, QStringLiteral("student")));
    }

    // A reviewer may use review mode but not edit the failure modes; an admin may do both.
    void aReviewerReviewsAndOnlyAnAdminEditsModes()
    {
        const QString url = databaseWithLogin(QStringLiteral("reviewing"), QStringLiteral("senior"), TeamRole::Reviewer);
        QVERIFY2(!url.isEmpty(), qPrintable(m_server->error()));
        for (const bool asAdmin : {false, true}) {
            WorkbenchWindow window;
            showActive(window);
            QVERIFY(openAndWait(window, m_path, asAdmin ? url : m_server->urlAs(QStringLiteral("reviewing"), QStringLiteral("senior"))));
            QCOMPARE(window.controller()->session()->teamRole().role, asAdmin ? TeamRole::Admin : TeamRole::Reviewer);
            QAction *review = window.actions()->action(actions::viewReview);
            QVERIFY(review->isEnabled());
            review->setChecked(true);
            QVERIFY(window.controller()->session()->reviewMode());
            QCOMPARE(window.actions()->action(actions::labelEditModes)->isEnabled(), asAdmin);
            QCOMPARE(window.annotationPanel()->modesButton()->isEnabled(), asAdmin);
            if (!asAdmin)
                QVERIFY(window.annotationPanel()->modesButton()->toolTip().contains(QStringLiteral("you (senior) are reviewer")));
        }
    }

    void modelFilesStayOutOfTheWorkingDirectory()
    {
        const QString url = m_server->createDatabase(QStringLiteral("workdir"));
        QVERIFY2(!url.isEmpty(), qPrintable(m_server->error()));
        QTemporaryDir workingDirectory;
        const QString previous = QDir::currentPath();
        QVERIFY(QDir::setCurrent(workingDirectory.path()));
        auto restore = qScopeGuard([&] { QDir::setCurrent(previous); });
        QString detectorFile;
        {
            WorkbenchWindow window;
            showActive(window);
            QVERIFY(openAndWait(window, m_path, url));
            detectorFile = window.controller()->session()->model()->detectorFile;
        }
        const QStringList written = QDir(workingDirectory.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
        QVERIFY2(written.isEmpty(), qPrintable(written.join(QStringLiteral(", "))));
        const QString dataLocation = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        QVERIFY2(detectorFile.startsWith(dataLocation + QStringLiteral("/models/")), qPrintable(detectorFile));
        QVERIFY(QFileInfo::exists(detectorFile));
    }
};

QTEST_MAIN(TestWorkbenchTeam)
#include "tst_workbenchteam.moc"
