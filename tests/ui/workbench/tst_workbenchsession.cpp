#include "workbenchtestdata.h"

#include "data/rolloutdataset.h"
#include "store/labelstore.h"
#include "store/storeerror.h"

#include <QSignalSpy>

#include <memory>

using namespace failurespot;
using namespace failurespot::testing;

// The session on its own, without a controller or a window: what it writes is in the label
// database, what it reads back is the database's, and it hands out plain values.
class TestWorkbenchSession : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    int m_serial = 0;

    QString newDatabase() { return m_dir.filePath(QStringLiteral("session%1.db").arg(++m_serial)); }

    static int firstFailure(const WorkbenchSession &s)
    {
        return firstInQueue(s, false);
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("workbenchsession"));
        m_path = simulate(m_dir, 2, 8);
    }

    void labelsGoNextToTheDatasetByDefault()
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"));
        QCOMPARE(s.databasePath(), defaultLabelDatabasePath(m_path));
        QVERIFY(!s.labelsElsewhere());
        QCOMPARE(s.annotator(), QStringLiteral("tester"));
        QCOMPARE(s.dataset()->size(), 16);
    }

    void recordedDatasetsNameTheFingerprintAndPath()
    {
        const QString db = newDatabase();
        QString fingerprint;
        {
            WorkbenchSession s(m_path, QStringLiteral("tester"), db);
            fingerprint = s.fingerprint();
        }
        const std::vector<RecordedDataset> datasets = WorkbenchSession::recordedDatasets(db);
        QCOMPARE(datasets.size(), size_t(1));
        QCOMPARE(datasets.front().fingerprint, fingerprint);
        QCOMPARE(datasets.front().path, QFileInfo(m_path).absoluteFilePath());
    }

    void recordedDatasetsOfAFileThatIsNoDatabaseThrow()
    {
        const QString junk = writeNonDatabase(m_dir, QStringLiteral("junk.db"));
        QVERIFY(QFileInfo(junk).size() == 4096);
        QVERIFY_THROWS_EXCEPTION(StoreError, WorkbenchSession::recordedDatasets(junk));
    }

    // A save is in the database at once; undo takes it out of both, redo puts it back.
    void saveUndoRedoReachTheDatabase()
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"), newDatabase());
        const int i = firstFailure(s);
        const QString key = s.dataset()->trajectory(i).key;
        QSignalSpy changed(&s, &WorkbenchSession::annotationChanged);
        s.save(labelBy(s, i, QStringLiteral("someone else"), Outcome::Failure, 4));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.first().first().toInt(), i);
        const std::optional<Annotation> stored = LabelStore(s.databasePath()).find(s.fingerprint(), key, QStringLiteral("tester"));
        QVERIFY(stored.has_value()); // saved under the session's annotator, whoever the label names
        QCOMPARE(stored->tDev, 4);
        QCOMPARE(s.annotation(i)->tDev, 4);
        QCOMPARE(s.labeledCount(), 1);
        QCOMPARE(s.newestChange(i)->annotator, QStringLiteral("tester"));
        QCOMPARE(s.queueRow(i).status, AnnotationStatus::Labeled);

        QCOMPARE(s.undo(), std::optional<int>(i));
        QVERIFY(!s.annotation(i).has_value());
        QVERIFY(!LabelStore(s.databasePath()).find(s.fingerprint(), key, QStringLiteral("tester")).has_value());
        QCOMPARE(s.labeledCount(), 0);
        QCOMPARE(s.redo(), std::optional<int>(i));
        QCOMPARE(s.annotation(i)->tDev, 4);
        QVERIFY(!s.redo().has_value()); // nothing more to redo
    }

    // Another annotator's label counts for this one once re-read; their own comes first.
    void othersLabelsCountUntilTheirOwn()
    {
        const QString db = newDatabase();
        WorkbenchSession alice(m_path, QStringLiteral("alice"), db);
        WorkbenchSession bob(m_path, QStringLiteral("bob"), db);
        const int i = firstFailure(alice);
        alice.save(labelBy(alice, i, QStringLiteral("alice"), Outcome::Failure, 3));
        QVERIFY(bob.humanLabels().empty());
        QSignalSpy reloaded(&bob, &WorkbenchSession::labelsReloaded);
        bob.reloadLabels();
        QCOMPARE(reloaded.count(), 1);
        QCOMPARE(bob.humanLabels().size(), size_t(1));
        QCOMPARE(bob.humanLabels().front().tDev, 3);
        QCOMPARE(bob.queueRow(i).annotator, QStringLiteral("alice"));
        QVERIFY(!bob.annotation(i).has_value()); // not bob's own
        bob.save(labelBy(bob, i, QStringLiteral("bob"), Outcome::Failure, 9));
        QCOMPARE(bob.humanLabels().front().tDev, 9);

        const std::vector<Annotation> everyone = bob.labelsOfEveryone(i);
        QStringList who;
        for (const Annotation &a : everyone)
            who << a.annotator;
        who.sort();
        QCOMPARE(who, (QStringList{QStringLiteral("alice"), QStringLiteral("bob")}));
    }

    // A lease this annotator holds is refused to another, who is told whose it is.
    void claimsNameTheOtherHolder()
    {
        const QString db = newDatabase();
        WorkbenchSession alice(m_path, QStringLiteral("alice"), db);
        WorkbenchSession bob(m_path, QStringLiteral("bob"), db);
        int refused = 0;
        for (int i = 0; i < alice.dataset()->size(); ++i) {
            QVERIFY(alice.claim(i).empty());
            const std::vector<Claim> holders = bob.claim(i);
            // Empty only in the agreement overlap, where two annotators may label at once.
            if (!holders.empty()) {
                QCOMPARE(holders.size(), size_t(1));
                QCOMPARE(holders.front().annotator, QStringLiteral("alice"));
                ++refused;
            }
        }
        QVERIFY(refused > 0);
    }

    void taxonomyEditsAreStoredUnderTheAnnotator()
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"), newDatabase());
        QVERIFY(s.taxonomy().find(QStringLiteral("slip")) == nullptr);
        s.addMode(QStringLiteral("slip"), QStringLiteral("Slip"), QStringLiteral("the object slides out"));
        QCOMPARE(s.taxonomy().find(QStringLiteral("slip"))->name, QStringLiteral("Slip"));
        s.renameMode(QStringLiteral("slip"), QStringLiteral("Object slip"));
        QCOMPARE(s.taxonomy().find(QStringLiteral("slip"))->name, QStringLiteral("Object slip"));
        s.setModeRetired(QStringLiteral("slip"), true);
        QVERIFY(s.taxonomy().find(QStringLiteral("slip"))->retired);
        QVERIFY_THROWS_EXCEPTION(StoreError, s.renameMode(QStringLiteral("no-such-mode"), QStringLiteral("x")));
    }

    void nothingSavedBeforeTheFirstModel()
    {
        WorkbenchSession s(m_path, QStringLiteral("tester"), newDatabase());
        QVERIFY(!s.model());
        QVERIFY(!s.currentVersion().has_value());
        QVERIFY(s.modelVersions().empty());
        const SavedModel saved = s.savedModel();
        QVERIFY(!saved.version.has_value());
        QVERIFY(!saved.request.has_value());
        QCOMPARE(s.budgetProgress(), std::make_pair(0, 0));
        // Without a model, rows have no rank and curves no scores.
        for (const QueueRow &row : s.queueRows())
            QCOMPARE(row.rank, 0);
        QVERIFY(s.curves(0).scores.size() == 0);
    }
};

QTEST_GUILESS_MAIN(TestWorkbenchSession)
#include "tst_workbenchsession.moc"
