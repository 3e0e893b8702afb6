#include "workbenchtestdata.h"

#include "actionregistry.h"
#include "queuemodel.h"
#include "queuepanel.h"
#include "workbenchactions.h"

#include "pgtestserver.h"

#include "data/rolloutdataset.h"
#include "store/labelchangenotifier.h"
#include "store/labelstore.h"
#include "store/workassignment.h"

#include <QAction>
#include <QTableView>

using namespace failurespot;
using namespace failurespot::testing;

// The workbench on a real PostgreSQL server (a throwaway one, as the store's tests use): keys
// label into the team database, another annotator's save shows up in place by NOTIFY, and the
// next trajectory handed out is one nobody else holds.
class TestWorkbenchTeam : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<PgTestServer> m_server;

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("team"));
        m_server = std::make_unique<PgTestServer>();
        if (!m_server->isRunning())
            QSKIP(qPrintable(QStringLiteral("no PostgreSQL test server: %1").arg(m_server->error())));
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
        QVERIFY(s->store().path().startsWith(QStringLiteral("postgres")));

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
        for (int i : s->split().pool)
            if (i != failed && i != theirs)
                ranked << s->dataset()->trajectory(i).key;
        QVERIFY(other.claim(s->fingerprint(), ranked.first(), QStringLiteral("bob")).granted ||
                inAgreementOverlap(ranked.first(), other.agreementFraction(s->fingerprint())));
        const int next = c->nextToLabel(ranked);
        QVERIFY(next >= 0);
        if (!inAgreementOverlap(ranked.first(), other.agreementFraction(s->fingerprint())))
            QVERIFY(s->dataset()->trajectory(next).key != ranked.first());
    }
};

QTEST_MAIN(TestWorkbenchTeam)
#include "tst_workbenchteam.moc"
