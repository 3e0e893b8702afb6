#include "workbenchtestdata.h"

#include "annotationcontroller.h"

#include "data/rolloutdataset.h"

#include <QFile>
#include <QSignalSpy>

using namespace failurespot;
using namespace failurespot::testing;

// The labeling loop without a window: opening, the current trajectory, the first model and its
// phases (reported from the worker thread), the taxonomy, and a reopened project's saved model.
class TestWorkbenchController : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

    static bool waitForModel(QSignalSpy &adopted) { return QTest::qWaitFor([&] { return !adopted.isEmpty(); }, 60000); }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("workbenchcontroller"));
        m_path = simulate(m_dir, 2, 8);
    }

    void aFileThatIsNotThereOpensNothing()
    {
        WorkbenchController c;
        QSignalSpy errors(&c, &WorkbenchController::errorOccurred);
        QVERIFY(!c.open(m_dir.filePath(QStringLiteral("missing.h5"))));
        QCOMPARE(errors.count(), 1);
        QCOMPARE(errors.first().first().toString(), QStringLiteral("Cannot open the dataset"));
        QVERIFY(!c.isOpen());
        QVERIFY(c.modelDescription().isEmpty());
    }

    // The first model: trained through its phases, recorded as version 1, ranking every row.
    void firstModelIsTrainedRecordedAndRanks()
    {
        WorkbenchController c;
        QSignalSpy opened(&c, &WorkbenchController::opened);
        QSignalSpy started(&c, &WorkbenchController::trainingStarted);
        QSignalSpy progress(&c, &WorkbenchController::trainingProgress);
        QSignalSpy ended(&c, &WorkbenchController::trainingEnded);
        QSignalSpy adopted(&c, &WorkbenchController::modelAdopted);
        QVERIFY(c.open(m_path, m_dir.filePath(QStringLiteral("first.db"))));
        QCOMPARE(opened.first().first().toString(), QFileInfo(m_path).absoluteFilePath());
        QCOMPARE(started.first().first().toString(), QStringLiteral("Training the detector"));
        QVERIFY(waitForModel(adopted));

        QList<TrainingPhase> phases;
        for (const QList<QVariant> &args : progress)
            if (phases.isEmpty() || phases.last() != args.first().value<TrainingPhase>())
                phases << args.first().value<TrainingPhase>();
        QCOMPARE(phases.first(), TrainingPhase::Loading);
        QVERIFY(phases.contains(TrainingPhase::WeakPretraining));
        QVERIFY(phases.indexOf(TrainingPhase::Scoring) > phases.indexOf(TrainingPhase::WeakPretraining));
        QVERIFY(!phases.contains(TrainingPhase::FineTuning)); // no labels yet

        QCOMPARE(c.modelDescription(), QStringLiteral("version 1: weak pretraining on 0 labels"));
        QCOMPARE(ended.last().first().toString(), QStringLiteral("Model ready: version 1: weak pretraining on 0 labels"));
        QCOMPARE(c.session()->modelVersions().size(), size_t(1));
        int ranked = 0;
        for (const QueueRow &row : c.session()->queueRows())
            ranked += row.rank > 0;
        QCOMPARE(ranked, c.session()->dataset()->size());
    }

    void currentTrajectoryBringsItsAxisCurvesAndLabel()
    {
        WorkbenchController c;
        QSignalSpy adopted(&c, &WorkbenchController::modelAdopted);
        QVERIFY(c.open(m_path, m_dir.filePath(QStringLiteral("current.db"))));
        QVERIFY(waitForModel(adopted));
        QSignalSpy shown(&c, &WorkbenchController::trajectoryShown);
        QSignalSpy curves(&c, &WorkbenchController::curvesChanged);
        QSignalSpy annotation(c.annotation(), &AnnotationController::annotationShown);
        c.setCurrentTrajectory(3);
        QCOMPARE(shown.count(), 1);
        QCOMPARE(shown.first().first().toInt(), 3);
        QCOMPARE(c.currentTrajectory(), 3);
        const TrajectoryInfo &info = c.session()->dataset()->trajectory(3);
        QCOMPARE(c.timeAxis().timestampCount(), info.numTimestamps);
        QCOMPARE(curves.count(), 1);
        QCOMPARE(c.currentCurves().key, info.key);
        QCOMPARE(int(c.currentCurves().scores.size()), info.numTimestamps);
        QCOMPARE(c.currentCurves().scoreName, QStringLiteral("p(t)")); // the MLP scores p_t
        QVERIFY(!annotation.isEmpty()); // the label in front of the annotator is this trajectory's
        QCOMPARE(annotation.last().first().value<Annotation>().trajectory, info.key);
        c.setCurrentTrajectory(3); // the same one again: nothing to redo
        QCOMPARE(shown.count(), 1);
        c.setCurrentTrajectory(-1);
        QCOMPARE(shown.last().first().toInt(), -1);
        QCOMPARE(c.currentTrajectory(), -1);
    }

    void modeChangesReachTheTaxonomy()
    {
        WorkbenchController c;
        QCOMPARE(c.changeMode({ModeChange::Add, QStringLiteral("slip"), QStringLiteral("Slip"), QString()}),
                 QStringLiteral("No label database is open."));
        QVERIFY(c.open(m_path, m_dir.filePath(QStringLiteral("modes.db"))));
        QSignalSpy changed(&c, &WorkbenchController::taxonomyChanged);
        QCOMPARE(c.changeMode({ModeChange::Add, QStringLiteral("slip"), QStringLiteral("Slip"), QStringLiteral("it slides")}), QString());
        QCOMPARE(changed.count(), 1);
        QVERIFY(changed.first().first().value<FailureTaxonomy>().find(QStringLiteral("slip")) != nullptr);
        QVERIFY(c.taxonomy().find(QStringLiteral("slip")) != nullptr);
        QVERIFY(!c.changeMode({ModeChange::Rename, QStringLiteral("no-such-mode"), QStringLiteral("x"), QString()}).isEmpty());
        QCOMPARE(changed.count(), 1);
    }

    // Reopened, the saved version is scored again, not trained or recorded again; when its
    // file is gone (another machine's), a notice says so and a detector is trained here.
    void reopenedProjectRescoresItsSavedModel()
    {
        const QString db = m_dir.filePath(QStringLiteral("reopen.db"));
        {
            WorkbenchController first;
            QSignalSpy adopted(&first, &WorkbenchController::modelAdopted);
            QVERIFY(first.open(m_path, db));
            QVERIFY(waitForModel(adopted));
        }
        QString detectorFile;
        {
            WorkbenchController again;
            QSignalSpy started(&again, &WorkbenchController::trainingStarted);
            QSignalSpy adopted(&again, &WorkbenchController::modelAdopted);
            QVERIFY(again.open(m_path, db));
            QCOMPARE(started.first().first().toString(), QStringLiteral("Scoring with the saved model"));
            QVERIFY(waitForModel(adopted));
            QCOMPARE(again.session()->model()->phase, TrainingPhase::Loaded);
            QCOMPARE(again.session()->modelVersions().size(), size_t(1));
            QCOMPARE(again.modelDescription(), QStringLiteral("version 1: weak pretraining on 0 labels"));
            detectorFile = again.session()->modelVersions().front().filePath;
        }
        QVERIFY(QFile::remove(detectorFile));
        WorkbenchController elsewhere;
        QSignalSpy started(&elsewhere, &WorkbenchController::trainingStarted);
        QVERIFY(elsewhere.open(m_path, db));
        QCOMPARE(started.first().first().toString(), QStringLiteral("Training the detector"));
        QCOMPARE(elsewhere.notices().size(), 1);
        QVERIFY2(elsewhere.notices().first().contains(detectorFile) && elsewhere.notices().first().contains(QStringLiteral("not on this machine")),
                 qPrintable(elsewhere.notices().first()));
    }
};

QTEST_MAIN(TestWorkbenchController)
#include "tst_workbenchcontroller.moc"
