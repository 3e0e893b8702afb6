#include "bothbackendstest.h"
#include "oldschemadatabase.h"
#include "storetestlabels.h"
#include "testfiles.h"

#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "store/datasetregistration.h"
#include "store/labelexport.h"
#include "store/labelimport.h"
#include "store/labelstore.h"
#include "store/moderesolver.h"
#include "store/schemamigrator.h"
#include "store/storebackend.h"
#include "store/storeerror.h"
#include "store/storemigration.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlQuery>

using namespace failurespot;

// Each label database's failure-mode taxonomy, on SQLite and PostgreSQL: the seed, edits with
// their events, validation against it, the upgrade from version 3, imports that meet unknown
// modes (CSV, JSON and a simulated file's ground truth), --strict-modes, mode maps, exports
// that carry id and name, and the copy between stores.
class TestTaxonomyStore : public BothBackendsTest
{
    Q_OBJECT

private:
    int m_counter = 0;
    QString m_sample;        // the test sample, ground truth with the simulator's names
    QString m_foreignSample; // the same with "object slip" / "Object_Slip" as gt_mode
    std::unique_ptr<RolloutDataset> m_dataset;
    QString m_fingerprint;

    std::unique_ptr<LabelStore> freshStore()
    {
        auto store = std::make_unique<LabelStore>(freshLocation());
        registerRolloutDataset(*store, *m_dataset);
        return store;
    }

    Annotation failure(const QString &mode, const QString &annotator = QStringLiteral("ann")) const
    {
        Annotation a = failureLabel(m_fingerprint, QStringLiteral("demo_2"), annotator, 2); // the failed rollout, T = 5
        a.failureMode = mode;
        return a;
    }

    QString writeFile(const QString &name, const QByteArray &bytes)
    {
        const QString file = m_dir.filePath(QStringLiteral("%1-%2").arg(++m_counter).arg(name));
        testfiles::writeBytes(file, bytes);
        return file;
    }

    LabelImportResult importFile(LabelStore &store, const QString &file, const LabelImportOptions &options = {})
    {
        std::vector<ImportProblem> problems;
        const auto rows = readLabelFile(file, labelFormatForFile(file), problems);
        return importLabels(store, rows, options, problems);
    }

    static QString firstProblem(const LabelImportResult &r)
    {
        return r.problems.empty() ? QString() : r.problems.front().text();
    }

public:
    // The base's initTestCase starts the server; the samples are written here, into its
    // temporary folder, once per executable.
    TestTaxonomyStore()
    {
        testfiles::Sample sample = testfiles::makeSample();
        m_sample = testfiles::writeSample(m_dir.filePath(QStringLiteral("sample.h5")), sample);
        // demo_2 failed with "object slip"; demo_10 recovered (1 -> 3) with another spelling.
        sample.trajectories[1].gtMode = QStringLiteral("object slip");
        sample.trajectories[0].gtTDev = 1;
        sample.trajectories[0].gtTRec = 3;
        sample.trajectories[0].gtMode = QStringLiteral("Object_Slip");
        m_foreignSample = testfiles::writeSample(m_dir.filePath(QStringLiteral("foreign.h5")), sample);
        m_dataset = openRolloutDataset(m_sample);
        m_fingerprint = datasetFingerprint(*m_dataset);
    }

private Q_SLOTS:
    // The schema's seed rows are the built-in list, in order, with the same names.
    void newDatabaseHoldsTheBuiltInModes()
    {
        LabelStore store(freshLocation());
        QCOMPARE(store.schemaVersion(), SchemaMigrator::latestVersion());
        QVERIFY(store.taxonomy().modes() == FailureTaxonomy::builtIn().modes());
        QVERIFY(store.taxonomyEvents().empty());
        QCOMPARE(store.latestTaxonomyEventId(), 0);
    }

    void editsAreEventsAndValidateLabels()
    {
        auto store = freshStore();
        // Unknown to the database: refused with the field and the list.
        try {
            store->save(failure(QStringLiteral("object-slip")));
            QFAIL("an unknown mode must be refused");
        } catch (const StoreError &e) {
            QCOMPARE(e.field(), QStringLiteral("failure_mode"));
            QVERIFY2(e.text().contains(QStringLiteral("'object-slip' is not one of: repeated-grasp")), qPrintable(e.text()));
        }
        const ModeDefinition added = store->addMode({QStringLiteral("object-slip"), QStringLiteral("object slip"),
                                                     QStringLiteral("the object leaves the gripper"), 0, false},
                                                    QStringLiteral("lead"));
        QCOMPARE(added.order, 6);
        QCOMPARE(store->save(failure(QStringLiteral("object-slip"))).failureMode, QStringLiteral("object-slip"));

        store->renameMode(QStringLiteral("object-slip"), QStringLiteral("slip out of the gripper"), QStringLiteral("lead"));
        store->setModeRetired(QStringLiteral("object-slip"), true, QStringLiteral("lead"));
        const FailureTaxonomy t = store->taxonomy();
        QCOMPARE(t.find(QStringLiteral("object-slip"))->name, QStringLiteral("slip out of the gripper"));
        QCOMPARE(t.find(QStringLiteral("object-slip"))->description, QStringLiteral("the object leaves the gripper"));
        QVERIFY(t.find(QStringLiteral("object-slip"))->retired);
        QVERIFY(!t.activeIds().contains(QStringLiteral("object-slip")));
        // Retired: the old label stays, and can still be edited with its mode.
        Annotation later = failure(QStringLiteral("object-slip"));
        later.tDev = 3;
        QCOMPARE(store->save(later).tDev, 3);
        // Retiring again changes nothing and writes no event.
        store->setModeRetired(QStringLiteral("object-slip"), true, QStringLiteral("lead"));

        const std::vector<TaxonomyEvent> events = store->taxonomyEvents();
        QCOMPARE(int(events.size()), 3);
        QCOMPARE(events[0].kind, QStringLiteral("add"));
        QVERIFY(events[0].before.isEmpty());
        QCOMPARE(events[1].kind, QStringLiteral("rename"));
        QCOMPARE(events[1].before.value(QStringLiteral("name")).toString(), QStringLiteral("object slip"));
        QCOMPARE(events[1].after.value(QStringLiteral("name")).toString(), QStringLiteral("slip out of the gripper"));
        QCOMPARE(events[2].kind, QStringLiteral("retire"));
        QCOMPARE(events[2].author, QStringLiteral("lead"));
        QCOMPARE(store->latestTaxonomyEventId(), events[2].id);
        QCOMPARE(int(store->taxonomyEvents(events[0].id).size()), 2);
        // The label events are the labels' own: two saves.
        QCOMPARE(int(store->events(m_fingerprint).size()), 2);
    }

    void refusedEditsChangeNothing_data()
    {
        QTest::addColumn<int>("edit");      // 0 add, 1 rename, 2 retire
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("kind");      // StoreError::Kind
        QTest::newRow("add a taken id") << 0 << "drop" << "dropped" << int(StoreError::Validation);
        QTest::newRow("add another's name") << 0 << "big-swings" << "Large_Amplitude motion" << int(StoreError::Validation);
        QTest::newRow("add a bad id") << 0 << "Big Swings" << "big swings" << int(StoreError::Validation);
        QTest::newRow("rename onto another's name") << 1 << "drop" << "stagnation" << int(StoreError::Validation);
        QTest::newRow("rename to nothing") << 1 << "drop" << " " << int(StoreError::Validation);
        QTest::newRow("rename an unknown mode") << 1 << "sneezing" << "sneeze" << int(StoreError::NotFound);
        QTest::newRow("retire an unknown mode") << 2 << "sneezing" << "" << int(StoreError::NotFound);
    }

    void refusedEditsChangeNothing()
    {
        QFETCH(int, edit);
        QFETCH(QString, id);
        QFETCH(QString, name);
        QFETCH(int, kind);
        LabelStore store(freshLocation());
        try {
            if (edit == 0)
                store.addMode({id, name, QString(), 0, false}, QStringLiteral("lead"));
            else if (edit == 1)
                store.renameMode(id, name, QStringLiteral("lead"));
            else
                store.setModeRetired(id, true, QStringLiteral("lead"));
            QFAIL("the edit must be refused");
        } catch (const StoreError &e) {
            QCOMPARE(int(e.kind()), kind);
            QCOMPARE(e.field(), QStringLiteral("failure_mode"));
        }
        QVERIFY(store.taxonomy().modes() == FailureTaxonomy::builtIn().modes());
        QVERIFY(store.taxonomyEvents().empty());
    }

    // A version-3 database with a labeled mode opens with the built-in taxonomy (step 4) and
    // on to the current version (tst_labelstore's upgradesAVersionFourDatabase guards the newest).
    void upgradesAVersionThreeDatabase()
    {
        const UpgradedDatabase u = upgradeOldSchemaDatabase(freshLocation(), 3, QStringLiteral("swinging"));
        QVERIFY2(u.error.isEmpty(), qPrintable(u.error));
        QVERIFY(SchemaMigrator::latestVersion() >= 4);
        QVERIFY(u.store->taxonomy().modes() == FailureTaxonomy::builtIn().modes());
        QCOMPARE(u.old->failureMode, QStringLiteral("swinging"));
        Annotation edited = *u.old;
        edited.tDev = 8;
        QCOMPARE(u.store->save(edited).failureMode, QStringLiteral("swinging"));
    }

    void importsAddUnknownModes_data()
    {
        QTest::addColumn<QString>("format");
        QTest::newRow("csv") << "csv";
        QTest::newRow("json") << "json";
        QTest::newRow("ground truth") << "ground truth";
    }

    // Two spellings of one foreign name become one new mode, and the labels carry its id.
    void importsAddUnknownModes()
    {
        QFETCH(QString, format);
        auto store = freshStore();
        std::vector<ImportRow> rows;
        LabelImportOptions options;
        options.annotator = QStringLiteral("importer");
        std::unique_ptr<RolloutDataset> foreign;
        if (format == QLatin1String("ground truth")) {
            foreign = openRolloutDataset(m_foreignSample);
            options.dataset = datasetFingerprint(*foreign);
            options.rollouts = foreign.get();
            rows = groundTruthRows(*foreign, options.dataset, QStringLiteral("simulated"));
        } else {
            options.dataset = m_fingerprint;
            const QByteArray text = format == QLatin1String("csv")
                ? QByteArray("trajectory,outcome,t_dev,t_rec,annotator,failure_mode\n"
                             "demo_2,failure,2,,ann,object slip\n"
                             "demo_10,recovered,1,3,ann,Object_Slip\n"
                             "demo1,clean success,,,ann,\n")
                : QByteArray(R"([{"trajectory": "demo_2", "outcome": "failure", "t_dev": 2, "annotator": "ann", "failure_mode": "object slip"},
                                 {"trajectory": "demo_10", "outcome": "recovered", "t_dev": 1, "t_rec": 3, "annotator": "ann", "failure_mode": "Object_Slip"}])");
            std::vector<ImportProblem> problems;
            rows = readLabelFile(writeFile(QStringLiteral("labels.") + format, text), format == QLatin1String("csv") ? LabelFormat::Csv : LabelFormat::Json,
                                 problems);
            QVERIFY(problems.empty());
        }
        const LabelImportResult result = importLabels(*store, rows, options);
        QVERIFY2(result.ok(), qPrintable(firstProblem(result)));
        QCOMPARE(int(result.newModes.size()), 1);
        QCOMPARE(result.newModes.front().id, QStringLiteral("object-slip"));
        QCOMPARE(result.newModes.front().name, QStringLiteral("object slip"));
        const FailureTaxonomy t = store->taxonomy();
        QCOMPARE(int(t.modes().size()), 6);
        QCOMPARE(t.find(QStringLiteral("object-slip"))->name, QStringLiteral("object slip"));
        const std::vector<TaxonomyEvent> events = store->taxonomyEvents();
        QCOMPARE(int(events.size()), 1);
        QCOMPARE(events.front().kind, QStringLiteral("add"));
        int withMode = 0;
        for (const Annotation &a : store->annotations(options.dataset)) {
            QVERIFY(a.failureMode.isEmpty() || a.failureMode == QLatin1String("object-slip"));
            withMode += a.failureMode.isEmpty() ? 0 : 1;
        }
        QCOMPARE(withMode, 2);
        // Again: nothing new, nothing changed.
        const LabelImportResult again = importLabels(*store, rows, options);
        QVERIFY(again.ok());
        QVERIFY(again.newModes.empty());
        QCOMPARE(again.added + again.replaced, 0);
    }

    // The simulator's names (and the paper's) are the built-in modes: no new ones.
    void simulatorNamesAddNoModes()
    {
        auto store = freshStore();
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        options.rollouts = m_dataset.get();
        options.strictModes = true;
        LabelImportResult result = importLabels(*store, groundTruthRows(*m_dataset, m_fingerprint, QStringLiteral("simulated")), options);
        QVERIFY2(result.ok(), qPrintable(firstProblem(result)));
        QVERIFY(result.newModes.empty());
        const QString file = writeFile(QStringLiteral("paper.csv"), "trajectory,outcome,t_dev,annotator,failure_mode\n"
                                                                     "demo_2,failure,2,ann,repeated ineffective actions\n");
        result = importFile(*store, file, options);
        QVERIFY2(result.ok(), qPrintable(firstProblem(result)));
        QCOMPARE(store->find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("ann"))->failureMode, QStringLiteral("repeated-grasp"));
        QVERIFY(store->taxonomyEvents().empty());
    }

    void strictModesRefuseAndChangeNothing()
    {
        auto store = freshStore();
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        options.strictModes = true;
        const QString file = writeFile(QStringLiteral("strict.csv"), "trajectory,outcome,t_dev,annotator,failure_mode\n"
                                                                      "demo_2,failure,2,ann,object slip\n");
        const LabelImportResult result = importFile(*store, file, options);
        QVERIFY(!result.ok());
        QCOMPARE(result.problems.front().field, QStringLiteral("failure_mode"));
        QVERIFY2(result.problems.front().message.contains(QStringLiteral("'object slip' is not one of:")), qPrintable(firstProblem(result)));
        QVERIFY(store->annotations(m_fingerprint).empty());
        QVERIFY(store->taxonomy().modes() == FailureTaxonomy::builtIn().modes());
    }

    // A refused row elsewhere in the file: the new mode is not added either.
    void refusedImportAddsNoMode()
    {
        auto store = freshStore();
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        const QString file = writeFile(QStringLiteral("bad.csv"), "trajectory,outcome,t_dev,annotator,failure_mode\n"
                                                                   "demo_2,failure,2,ann,object slip\n"
                                                                   "demo_2,failure,99,bob,\n");
        const LabelImportResult result = importFile(*store, file, options);
        QVERIFY(!result.ok());
        QCOMPARE(result.problems.front().field, QStringLiteral("t_dev"));
        QVERIFY(store->taxonomyEvents().empty());
        QCOMPARE(int(store->taxonomy().modes().size()), 5);
    }

    void modeMapMapsOntoExistingIds()
    {
        auto store = freshStore();
        const QString map = writeFile(QStringLiteral("map.csv"), "name,mode\nobject slip,drop\n");
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        options.modeMap = readModeMap(map, store->taxonomy());
        const QString file = writeFile(QStringLiteral("mapped.csv"), "trajectory,outcome,t_dev,annotator,failure_mode\n"
                                                                      "demo_2,failure,2,ann,Object-Slip\n");
        const LabelImportResult result = importFile(*store, file, options);
        QVERIFY2(result.ok(), qPrintable(firstProblem(result)));
        QVERIFY(result.newModes.empty());
        QCOMPARE(store->find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("ann"))->failureMode, QStringLiteral("drop"));
    }

    // Every export carries the id and the name; a CSV or JSON export imported into another
    // database brings the custom mode with its name.
    void exportsCarryIdAndName()
    {
        auto store = freshStore();
        store->addMode({QStringLiteral("object-slip"), QStringLiteral("object slip"), QString(), 0, false}, QStringLiteral("lead"));
        store->save(failure(QStringLiteral("object-slip")));
        const LabelSet set = collectLabels(*store);
        const QByteArray csv = exportLabels(set, LabelFormat::Csv);
        QVERIFY2(csv.contains(",failure_mode,failure_mode_name,"), csv.constData());
        QVERIFY2(csv.contains(",object-slip,object slip,"), csv.constData());
        const QJsonObject row = QJsonDocument::fromJson(exportLabels(set, LabelFormat::Json)).object()
                                    .value(QStringLiteral("annotations")).toArray().first().toObject();
        QCOMPARE(row.value(QStringLiteral("failure_mode")).toString(), QStringLiteral("object-slip"));
        QCOMPARE(row.value(QStringLiteral("failure_mode_name")).toString(), QStringLiteral("object slip"));
        const QByteArray studio = exportLabels(set, LabelFormat::LabelStudio);
        QVERIFY(studio.contains("\"failure_mode_name\": \"object slip\""));
        QVERIFY(exportLabels(set, LabelFormat::Elan).contains("failure: object slip [object-slip]"));

        for (const char *suffix : {"csv", "json"}) {
            const QString file = writeFile(QStringLiteral("export.") + QLatin1String(suffix),
                                           exportLabels(set, parseLabelFormat(QLatin1String(suffix)).value()));
            auto other = freshStore();
            const LabelImportResult result = importFile(*other, file);
            QVERIFY2(result.ok(), qPrintable(firstProblem(result)));
            QCOMPARE(int(result.newModes.size()), 1);
            QCOMPARE(other->taxonomy().find(QStringLiteral("object-slip"))->name, QStringLiteral("object slip"));
            QCOMPARE(other->find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("ann"))->failureMode, QStringLiteral("object-slip"));
        }
    }

    void copyCarriesTheTaxonomy()
    {
        auto store = freshStore();
        store->addMode({QStringLiteral("collision"), QStringLiteral("collision"), QString(), 0, false}, QStringLiteral("lead"));
        store->save(failure(QStringLiteral("collision")));
        LabelStore target(m_dir.filePath(QStringLiteral("copy%1.db").arg(++m_counter)));
        copyLabelStore(*store, target, false);
        QVERIFY(target.taxonomy().modes() == store->taxonomy().modes());
        QCOMPARE(int(target.taxonomyEvents().size()), 1);
        QCOMPARE(target.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("ann"))->failureMode, QStringLiteral("collision"));
    }
};

QTEST_GUILESS_MAIN(TestTaxonomyStore)
#include "tst_taxonomystore.moc"
