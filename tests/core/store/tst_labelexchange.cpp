#include "storetestlabels.h"
#include "testfiles.h"

#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "store/datasetregistration.h"
#include "store/elanformat.h"
#include "store/labelexport.h"
#include "store/labelimport.h"
#include "store/storeerror.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <map>

using namespace failurespot;

// Label export and import: csv/json round trips, Label Studio and ELAN contents, rejections
// per row, --force and the simulated ground truth.
class TestLabelExchange : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_sample;
    std::unique_ptr<RolloutDataset> m_dataset;
    QString m_fingerprint;
    int m_dbSerial = 0;

    QString newDatabase() { return m_dir.filePath(QStringLiteral("labels%1.db").arg(++m_dbSerial)); }

    Annotation label(const QString &trajectory, const QString &annotator, Outcome outcome, int tDev = -1, int tRec = -1) const
    {
        return storeTestLabel(m_fingerprint, trajectory, annotator, outcome, tDev, tRec);
    }

    // demo1 (T 7, success), demo_2 (T 5, failed), demo_10 (T 6, success), two annotators.
    void fill(LabelStore &store) const
    {
        registerRolloutDataset(store, *m_dataset);
        Annotation fail = label(QStringLiteral("demo_2"), QStringLiteral("alice"), Outcome::Failure, 2);
        fail.note = QStringLiteral("gripper \"slips\", then\nstalls");
        fail.failureMode = QStringLiteral("stagnation");
        fail.secondsSpent = 12.25;
        fail.timestepsWatched = 4;
        store.save(fail);
        store.save(label(QStringLiteral("demo_2"), QStringLiteral("bob"), Outcome::Failure, 3));
        store.save(label(QStringLiteral("demo1"), QStringLiteral("alice"), Outcome::CleanSuccess));
        Annotation recovered = label(QStringLiteral("demo_10"), QStringLiteral("bob"), Outcome::Recovered, 1, 4);
        recovered.failureMode = QStringLiteral("drop");
        recovered.secondsSpent = 3.1;
        recovered.timestepsWatched = 6; // T = 6: all of it
        store.save(recovered);
        Annotation unclear = label(QStringLiteral("demo_10"), QStringLiteral("alice"), Outcome::Recovered);
        unclear.outcome.reset();
        unclear.status = AnnotationStatus::Unclear;
        store.save(unclear);
    }

    QByteArray readAll(const QString &file)
    {
        QFile f(file);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

    void roundTrip(LabelFormat format, const QString &suffix)
    {
        LabelStore first(newDatabase());
        fill(first);
        const QString a = m_dir.filePath(QStringLiteral("a") + suffix), b = m_dir.filePath(QStringLiteral("b") + suffix);
        writeLabelFile(collectLabels(first), format, a);

        LabelStore second(newDatabase());
        std::vector<ImportProblem> problems;
        const std::vector<ImportRow> rows = readLabelFile(a, format, problems);
        QVERIFY(problems.empty());
        QCOMPARE(int(rows.size()), 5);
        LabelImportOptions options;
        options.dataset = datasetFingerprint(*m_dataset);
        options.rollouts = m_dataset.get();
        const LabelImportResult result = importLabels(second, rows, options);
        QVERIFY2(result.ok(), qPrintable(result.problems.empty() ? QString() : result.problems.front().text()));
        QCOMPARE(result.added, 5);
        writeLabelFile(collectLabels(second), format, b);
        QCOMPARE(readAll(b), readAll(a));
        // Times are the first store's, not the import's.
        const auto original = first.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("alice"));
        const auto copied = second.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("alice"));
        QCOMPARE(copied->created, original->created);
        QCOMPARE(copied->updated, original->updated);
        QCOMPARE(copied->note, original->note);
        // Importing the same file again changes nothing and is not a conflict.
        const LabelImportResult again = importLabels(second, rows, options);
        QVERIFY(again.ok());
        QCOMPARE(again.unchanged, 5);
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_sample = testfiles::writeSample(m_dir.filePath(QStringLiteral("sample.h5")), testfiles::makeSample());
        m_dataset = openRolloutDataset(m_sample);
        m_fingerprint = datasetFingerprint(*m_dataset);
    }

    void csvRoundTrip()
    {
        roundTrip(LabelFormat::Csv, QStringLiteral(".csv"));
        const QByteArray csv = readAll(m_dir.filePath(QStringLiteral("a.csv")));
        QVERIFY(csv.startsWith("trajectory,dataset,outcome,status,t_dev,t_rec,annotator,note,failure_mode,failure_mode_name,seconds_spent,"
                               "timesteps_watched,source,created,updated\n"));
        QVERIFY(!csv.contains(",-1,"));
        // demo1, alice, clean success: no t_dev, t_rec, failure mode -> empty fields; no time recorded.
        QVERIFY(csv.contains("demo1," + m_fingerprint.toUtf8() + ",clean success,labeled,,,alice,,,,0,0,human,"));
        QVERIFY(csv.contains(",recovered,labeled,1,4,bob,,drop,missed or dropped object,3.1,6,human,"));
        QVERIFY(csv.contains("\"gripper \"\"slips\"\", then\nstalls\""));
    }

    void jsonRoundTrip()
    {
        roundTrip(LabelFormat::Json, QStringLiteral(".json"));
        const QJsonObject doc = QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("a.json")))).object();
        QCOMPARE(doc[QStringLiteral("format")].toString(), QStringLiteral("failurespot-labels"));
        const QJsonArray rows = doc[QStringLiteral("annotations")].toArray();
        QCOMPARE(rows.size(), 5);
        const QJsonObject clean = rows[0].toObject();
        QCOMPARE(clean[QStringLiteral("trajectory")].toString(), QStringLiteral("demo1"));
        QVERIFY(clean[QStringLiteral("t_dev")].isNull());
        QVERIFY(clean[QStringLiteral("t_rec")].isNull());
        const QJsonObject failed = rows[1].toObject(); // demo_2, alice
        QCOMPARE(failed[QStringLiteral("seconds_spent")].toDouble(), 12.25);
        QCOMPARE(failed[QStringLiteral("timesteps_watched")].toInt(), 4);
    }

    // What a label cost survives export -> import in both lossless formats.
    void recordedCostRoundTrips_data()
    {
        QTest::addColumn<int>("format");
        QTest::newRow("csv") << int(LabelFormat::Csv);
        QTest::newRow("json") << int(LabelFormat::Json);
    }
    void recordedCostRoundTrips()
    {
        QFETCH(int, format);
        LabelStore first(newDatabase());
        fill(first);
        const QString file = m_dir.filePath(format == int(LabelFormat::Csv) ? QStringLiteral("cost.csv") : QStringLiteral("cost.json"));
        writeLabelFile(collectLabels(first), LabelFormat(format), file);
        LabelStore second(newDatabase());
        std::vector<ImportProblem> problems;
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        options.rollouts = m_dataset.get();
        const std::vector<ImportRow> rows = readLabelFile(file, LabelFormat(format), problems);
        QVERIFY(problems.empty());
        QVERIFY(importLabels(second, rows, options).ok());
        for (const Annotation &a : first.annotations(m_fingerprint)) {
            const auto copied = second.find(m_fingerprint, a.trajectory, a.annotator);
            QVERIFY(copied);
            QCOMPARE(copied->secondsSpent, a.secondsSpent);
            QCOMPARE(copied->timestepsWatched, a.timestepsWatched);
        }
        QCOMPARE(second.find(m_fingerprint, QStringLiteral("demo_10"), QStringLiteral("bob"))->timestepsWatched, 6);
    }

    // Files from before the column (or other tools) import with 0 timesteps watched: not measured.
    void filesWithoutTimestepsWatchedImport()
    {
        const QString file = m_dir.filePath(QStringLiteral("older.csv"));
        testfiles::writeBytes(file, QStringLiteral("trajectory,dataset,outcome,status,t_dev,t_rec,annotator,seconds_spent\n"
                                                   "demo_2,%1,failure,labeled,2,,carol,7.5\n")
                                        .arg(m_fingerprint)
                                        .toUtf8());
        LabelStore store(newDatabase());
        registerRolloutDataset(store, *m_dataset);
        std::vector<ImportProblem> problems;
        const std::vector<ImportRow> rows = readLabelFile(file, LabelFormat::Csv, problems);
        QVERIFY(problems.empty());
        QVERIFY(importLabels(store, rows, LabelImportOptions{}).ok());
        const auto a = store.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("carol"));
        QVERIFY(a);
        QCOMPARE(a->secondsSpent, 7.5);
        QCOMPARE(a->timestepsWatched, 0);
    }

    // A bad timesteps_watched is refused per row, naming the field.
    void badTimestepsWatchedIsRefused_data()
    {
        QTest::addColumn<QString>("suffix");
        QTest::addColumn<QByteArray>("row");
        QTest::addColumn<QString>("words");
        QTest::newRow("csv: not a number") << ".csv" << QByteArray("many") << "'many' is not a number";
        QTest::newRow("csv: beyond T") << ".csv" << QByteArray("6") << "outside [0, T = 5]";
        QTest::newRow("json: a fraction") << ".json" << QByteArray("2.5") << "whole number";
        QTest::newRow("json: negative") << ".json" << QByteArray("-1") << "whole number";
        QTest::newRow("json: text") << ".json" << QByteArray("\"4\"") << "whole number";
    }
    void badTimestepsWatchedIsRefused()
    {
        QFETCH(QString, suffix);
        QFETCH(QByteArray, row);
        QFETCH(QString, words);
        const QByteArray fp = m_fingerprint.toUtf8();
        const QString file = m_dir.filePath(QStringLiteral("bad-watched") + suffix);
        if (suffix == QLatin1String(".csv"))
            testfiles::writeBytes(file, "trajectory,dataset,outcome,status,t_dev,annotator,timesteps_watched\n"
                                        "demo_2," + fp + ",failure,labeled,2,carol," + row + "\n");
        else
            testfiles::writeBytes(file, "[{\"trajectory\": \"demo_2\", \"dataset\": \"" + fp +
                                            "\", \"outcome\": \"failure\", \"t_dev\": 2, \"annotator\": \"carol\", "
                                            "\"timesteps_watched\": " + row + "}]");
        LabelStore store(newDatabase());
        registerRolloutDataset(store, *m_dataset);
        std::vector<ImportProblem> problems;
        const auto rows = readLabelFile(file, labelFormatForFile(file), problems);
        const LabelImportResult result = importLabels(store, rows, LabelImportOptions{}, problems);
        QVERIFY(!result.ok());
        QCOMPARE(int(result.problems.size()), 1);
        QCOMPARE(result.problems[0].row, 1);
        QCOMPARE(result.problems[0].trajectory, QStringLiteral("demo_2"));
        QCOMPARE(result.problems[0].field, QStringLiteral("timesteps_watched"));
        QVERIFY2(result.problems[0].message.contains(words), qPrintable(result.problems[0].text()));
        QVERIFY(store.annotations(m_fingerprint).empty());
    }

    void labelStudioTasks()
    {
        LabelStore store(newDatabase());
        fill(store);
        const QJsonArray tasks = QJsonDocument::fromJson(exportLabels(collectLabels(store), LabelFormat::LabelStudio)).array();
        QCOMPARE(tasks.size(), 3);
        std::map<QString, QJsonObject> byKey;
        for (const QJsonValue &t : tasks)
            byKey[t[QStringLiteral("data")][QStringLiteral("trajectory")].toString()] = t.toObject();
        const QJsonArray failed = byKey[QStringLiteral("demo_2")][QStringLiteral("annotations")].toArray();
        QCOMPARE(failed.size(), 2); // alice and bob
        QCOMPARE(failed[0][QStringLiteral("meta")][QStringLiteral("annotator")].toString(), QStringLiteral("alice"));
        QCOMPARE(failed[0][QStringLiteral("lead_time")].toDouble(), 12.25);
        QCOMPARE(failed[0][QStringLiteral("meta")][QStringLiteral("timesteps_watched")].toInt(), 4);
        const QJsonObject result = failed[0][QStringLiteral("result")].toArray()[0].toObject();
        QCOMPARE(result[QStringLiteral("type")].toString(), QStringLiteral("timelinelabels"));
        const QJsonObject range = result[QStringLiteral("value")][QStringLiteral("ranges")].toArray()[0].toObject();
        QCOMPARE(range[QStringLiteral("start")].toInt(), 2);
        QCOMPARE(range[QStringLiteral("end")].toInt(), 4); // T - 1
        QCOMPARE(result[QStringLiteral("value")][QStringLiteral("timelinelabels")].toArray()[0].toString(), QStringLiteral("failure"));
        QCOMPARE(failed[1][QStringLiteral("result")].toArray()[0][QStringLiteral("value")][QStringLiteral("ranges")][0][QStringLiteral("start")].toInt(), 3);
        // Recovered 1 -> 4: the segment ends at t_rec - 1.
        const QJsonArray recovered = byKey[QStringLiteral("demo_10")][QStringLiteral("annotations")].toArray();
        QCOMPARE(recovered.size(), 2);
        QVERIFY(recovered[0][QStringLiteral("result")].toArray().isEmpty()); // alice: unclear, no segment
        const QJsonObject r = recovered[1][QStringLiteral("result")][0][QStringLiteral("value")][QStringLiteral("ranges")][0].toObject();
        QCOMPARE(r[QStringLiteral("start")].toInt(), 1);
        QCOMPARE(r[QStringLiteral("end")].toInt(), 3);
        // A clean success is an annotation with an empty result.
        QCOMPARE(byKey[QStringLiteral("demo1")][QStringLiteral("annotations")].toArray().size(), 1);
        QVERIFY(byKey[QStringLiteral("demo1")][QStringLiteral("annotations")][0][QStringLiteral("result")].toArray().isEmpty());
    }

    void elanDocument()
    {
        LabelStore store(newDatabase());
        fill(store);
        const QByteArray eaf = exportLabels(collectLabels(store), LabelFormat::Elan);
        QXmlStreamReader xml(eaf);
        std::map<QString, qint64> slots;
        std::map<QString, std::vector<std::tuple<QString, QString, QString>>> tiers; // tier -> (ref1, ref2, value)
        QString tier, ref1, ref2, timeUnits, format;
        while (!xml.atEnd()) {
            if (xml.readNext() != QXmlStreamReader::StartElement)
                continue;
            const auto name = xml.name();
            const auto attr = xml.attributes();
            if (name == QLatin1String("ANNOTATION_DOCUMENT"))
                format = attr.value(QLatin1String("FORMAT")).toString();
            else if (name == QLatin1String("HEADER"))
                timeUnits = attr.value(QLatin1String("TIME_UNITS")).toString();
            else if (name == QLatin1String("TIME_SLOT"))
                slots[attr.value(QLatin1String("TIME_SLOT_ID")).toString()] = attr.value(QLatin1String("TIME_VALUE")).toLongLong();
            else if (name == QLatin1String("TIER"))
                tier = attr.value(QLatin1String("TIER_ID")).toString();
            else if (name == QLatin1String("ALIGNABLE_ANNOTATION")) {
                ref1 = attr.value(QLatin1String("TIME_SLOT_REF1")).toString();
                ref2 = attr.value(QLatin1String("TIME_SLOT_REF2")).toString();
            } else if (name == QLatin1String("ANNOTATION_VALUE"))
                tiers[tier].emplace_back(ref1, ref2, xml.readElementText());
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QCOMPARE(format, QStringLiteral("3.0"));
        QCOMPARE(timeUnits, QStringLiteral("milliseconds"));
        QCOMPARE(int(tiers.size()), 3); // trajectory, alice, bob
        // The trajectories lie end to end in store order: demo1 [0, 700), demo_2 [700, 1200),
        // demo_10 [1200, 1800) at 100 ms per timestamp.
        const auto &spans = tiers[QStringLiteral("trajectory")];
        QCOMPARE(int(spans.size()), 3);
        QCOMPARE(std::get<2>(spans[1]), QStringLiteral("demo_2"));
        QCOMPARE(slots[std::get<0>(spans[1])], 700LL);
        QCOMPARE(slots[std::get<1>(spans[1])], 1200LL);
        // alice: demo_2 failure from t_dev 2 to the end -> [900, 1200).
        const auto &alice = tiers[QStringLiteral("alice")];
        QCOMPARE(int(alice.size()), 1);
        // The value names the mode people read and the id the store keeps.
        QCOMPARE(std::get<2>(alice[0]), QStringLiteral("failure: stagnation [stagnation]"));
        QCOMPARE(slots[std::get<0>(alice[0])], 700LL + 2 * kElanMsPerTimestamp);
        QCOMPARE(slots[std::get<1>(alice[0])], 1200LL);
        // bob: demo_2 from 3 -> [1000, 1200); demo_10 recovered 1 -> 4 -> [1300, 1600).
        const auto &bob = tiers[QStringLiteral("bob")];
        QCOMPARE(int(bob.size()), 2);
        QCOMPARE(slots[std::get<0>(bob[0])], 1000LL);
        QCOMPARE(std::get<2>(bob[0]), QStringLiteral("failure"));
        QCOMPARE(std::get<2>(bob[1]), QStringLiteral("recovered: missed or dropped object [drop]"));
        QCOMPARE(slots[std::get<0>(bob[1])], 1300LL);
        QCOMPARE(slots[std::get<1>(bob[1])], 1600LL);
    }

    void rejectionsArePerRowAndChangeNothing()
    {
        const QString db = newDatabase();
        LabelStore store(db);
        fill(store);
        const auto before = store.annotations(m_fingerprint);
        const QString file = m_dir.filePath(QStringLiteral("bad.csv"));
        const QString fp = m_fingerprint;
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("trajectory,dataset,outcome,status,t_dev,t_rec,annotator\n"
                               "demo1,%1,clean success,labeled,,,carol\n"      // 1: valid
                               "demo_99,%1,failure,labeled,1,,carol\n"         // 2: unknown trajectory
                               "demo_2,%1,failure,labeled,5,,carol\n"          // 3: t_dev >= T = 5
                               "demo_2,%1,failure,labeled,4,,alice\n"          // 4: conflicts with alice's 2
                               "demo_10,%1,failure,labeled,1,,carol\n"         // 5: demo_10 succeeded
                               "demo1,%1,clean success,labeled,x,,carol\n"     // 6: not a number
                               "demo1,%1,clean success,labeled,,,carol\n")     // 7: repeats row 1
                    .arg(fp)
                    .toUtf8());
        f.close();
        std::vector<ImportProblem> problems;
        const auto rows = readLabelFile(file, LabelFormat::Csv, problems);
        const LabelImportResult result = importLabels(store, rows, LabelImportOptions{}, problems);
        QVERIFY(!result.ok());
        std::map<int, ImportProblem> byRow;
        for (const ImportProblem &p : result.problems)
            byRow[p.row] = p;
        QCOMPARE(int(byRow.size()), 6);
        QCOMPARE(byRow[2].trajectory, QStringLiteral("demo_99"));
        QCOMPARE(byRow[2].field, QStringLiteral("trajectory"));
        QCOMPARE(byRow[3].field, QStringLiteral("t_dev"));
        QVERIFY(byRow[3].message.contains(QStringLiteral("T = 5")));
        QCOMPARE(byRow[4].field, QStringLiteral("t_dev"));
        QVERIFY(byRow[4].message.contains(QStringLiteral("--force")));
        QCOMPARE(byRow[5].field, QStringLiteral("outcome"));
        QCOMPARE(byRow[6].field, QStringLiteral("t_dev"));
        QCOMPARE(byRow[7].field, QStringLiteral("annotator"));
        QVERIFY(byRow[7].message.contains(QStringLiteral("row 1")));
        QVERIFY(byRow[2].text().startsWith(QStringLiteral("row 2: trajectory 'demo_99': field 'trajectory': ")));
        // Nothing was written, not even the valid row 1.
        const auto after = store.annotations(m_fingerprint);
        QCOMPARE(after.size(), before.size());
        QVERIFY(!store.find(m_fingerprint, QStringLiteral("demo1"), QStringLiteral("carol")));

        // An unregistered dataset is named per row too.
        LabelStore empty(newDatabase());
        const LabelImportResult unregistered = importLabels(empty, rows, LabelImportOptions{});
        QVERIFY(!unregistered.ok());
        QCOMPARE(unregistered.problems.front().field, QStringLiteral("dataset"));
        QVERIFY(empty.datasets().isEmpty());
    }

    void forceOverwritesButNeverWritesInvalid()
    {
        LabelStore store(newDatabase());
        fill(store);
        std::vector<ImportRow> rows = {{1, label(QStringLiteral("demo_2"), QStringLiteral("alice"), Outcome::Failure, 4)}};
        LabelImportOptions options;
        QVERIFY(!importLabels(store, rows, options).ok());
        options.force = true;
        const LabelImportResult forced = importLabels(store, rows, options);
        QVERIFY(forced.ok());
        QCOMPARE(forced.replaced, 1);
        QCOMPARE(store.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("alice"))->tDev, 4);
        // An invalid overwrite is still refused, and refuses the valid row with it.
        rows = {{1, label(QStringLiteral("demo_2"), QStringLiteral("bob"), Outcome::Failure, 1)},
                {2, label(QStringLiteral("demo_2"), QStringLiteral("alice"), Outcome::CleanSuccess)}};
        const LabelImportResult invalid = importLabels(store, rows, options);
        QVERIFY(!invalid.ok());
        QCOMPARE(int(invalid.problems.size()), 1);
        QCOMPARE(invalid.problems[0].row, 2);
        QCOMPARE(invalid.problems[0].field, QStringLiteral("outcome"));
        QCOMPARE(store.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("bob"))->tDev, 3);
    }

    void groundTruthImport()
    {
        LabelStore store(newDatabase());
        LabelImportOptions options;
        options.dataset = m_fingerprint;
        options.rollouts = m_dataset.get();
        int skipped = -1;
        const auto rows = groundTruthRows(*m_dataset, m_fingerprint, QStringLiteral("simulated"), &skipped);
        QCOMPARE(skipped, 0);
        QCOMPARE(int(rows.size()), 3);
        const LabelImportResult result = importLabels(store, rows, options);
        QVERIFY2(result.ok(), qPrintable(result.problems.empty() ? QString() : result.problems.front().text()));
        QCOMPARE(result.added, 3);
        const auto failed = store.find(m_fingerprint, QStringLiteral("demo_2"), QStringLiteral("simulated"));
        QVERIFY(failed);
        QCOMPARE(*failed->outcome, Outcome::Failure);
        QCOMPARE(failed->tDev, 2);
        QCOMPARE(failed->tRec, -1);
        QCOMPARE(failed->failureMode, QStringLiteral("stagnation"));
        QCOMPARE(failed->source, AnnotationSource::Simulated);
        const auto clean = store.find(m_fingerprint, QStringLiteral("demo1"), QStringLiteral("simulated"));
        QCOMPARE(*clean->outcome, Outcome::CleanSuccess);
        QCOMPARE(clean->tDev, -1);
        QVERIFY(clean->failureMode.isEmpty());
        // A second run is a no-op.
        QCOMPARE(importLabels(store, rows, options).unchanged, 3);
    }

    void unreadableFilesNameTheFile()
    {
        std::vector<ImportProblem> problems;
        const QString missing = m_dir.filePath(QStringLiteral("missing.csv"));
        try {
            readLabelFile(missing, LabelFormat::Csv, problems);
            QFAIL("no error");
        } catch (const StoreError &e) {
            QVERIFY(e.text().contains(missing));
        }
        const QString bad = m_dir.filePath(QStringLiteral("bad.json"));
        testfiles::writeBytes(bad, "{not json");
        QVERIFY_THROWS_EXCEPTION(StoreError, readLabelFile(bad, LabelFormat::Json, problems));
    }
};

QTEST_GUILESS_MAIN(TestLabelExchange)
#include "tst_labelexchange.moc"
