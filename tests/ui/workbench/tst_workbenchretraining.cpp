#include "workbenchtestdata.h"

#include "playbackcontroller.h"
#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"

#include "data/rolloutdataset.h"
#include "store/labelstore.h"

#include <QElapsedTimer>
#include <QItemSelectionModel>
#include <QSignalSpy>
#include <QTableView>
#include <QTimer>

using namespace failurespot;
using namespace failurespot::testing;

// Retraining runs beside the annotator: the GUI thread keeps ticking, the annotator keeps
// their trajectory, and the queue comes back ranked by the new model.
class TestWorkbenchRetraining : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;

    // Labels a few queue trajectories with the simulator's ground truth, as an annotator would.
    static void labelSome(WorkbenchSession &s, int count)
    {
        for (int i : s.audit().others) {
            if (count == 0)
                break;
            s.save(groundTruthLabel(s.dataset()->trajectory(i)));
            --count;
        }
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("retraining"));
        m_path = simulate(m_dir, 3, 30, 256, 32);
    }

    void guiStaysResponsiveAndKeepsTheSelection()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(window.openDataset(m_path));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr, 120000);
        labelSome(*c->session(), 8);
        QueuePanel *queue = window.queuePanel();
        const int chosen = queue->proxy()->index(4, 0).data(QueueModel::IndexRole).toInt();
        queue->selectTrajectory(chosen);
        QCOMPARE(c->currentTrajectory(), chosen);
        const size_t versionsBefore = c->session()->modelVersions().size();

        QSignalSpy ended(c, &WorkbenchController::trainingEnded);
        QSignalSpy adopted(c, &WorkbenchController::modelAdopted);
        // The GUI thread ticks every 10 ms and steps the video, as an annotator would while
        // training runs; the longest gap between ticks is what the annotator feels.
        QElapsedTimer clock;
        qint64 last = 0, longestGap = 0, longestAt = 0;
        int ticks = 0;
        QTimer ticker;
        ticker.setTimerType(Qt::PreciseTimer);
        connect(&ticker, &QTimer::timeout, this, [&] {
            const qint64 now = clock.elapsed();
            if (now - last > longestGap)
                longestAt = now;
            longestGap = std::max(longestGap, now - last);
            last = now;
            ++ticks;
            c->playback()->step(ticks % 20 < 10 ? 1 : -1);
        });
        // An LSTM from scratch (weak pretraining, then fine-tuning) takes long enough to matter.
        WorkbenchSettings::detectorKind().set(QStringLiteral("lstm"));
        // Entropy, whose order by U is checked below (the default is stratified since the
        // label-efficiency study; its clusters do not order by U).
        WorkbenchSettings::selectionStrategy().set(QStringLiteral("entropy"));
        c->retrainNow();
        clock.start();
        ticker.start(10);
        // 300 s, times FS_TEST_TIME_FACTOR under a sanitizer (ThreadSanitizer's took 425 s).
        QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty(), 300000 * testTimeFactor());
        ticker.stop();
        qInfo("retraining took %lld ms, %d ticks, longest GUI gap %lld ms ending at %lld ms", clock.elapsed(), ticks,
              longestGap, longestAt);
        // A new kind starts from weak pretraining, which is a version of its own.
        QCOMPARE(adopted.count(), 2);
        QVERIFY2(ticks > 20, "training finished too fast to measure anything");
        // 100 ms, times FS_TEST_TIME_FACTOR under a sanitizer, whose GUI thread is slower too.
        const qint64 allowedGap = 100 * testTimeFactor();
        QVERIFY2(longestGap < allowedGap, qPrintable(QStringLiteral("the GUI thread stalled for %1 ms").arg(longestGap)));

        // A new version, fine-tuned on the labels, ranks the queue.
        const auto model = c->session()->model();
        QCOMPARE(trainingPhaseId(model->phase), QStringLiteral("fine-tuning"));
        QCOMPARE(model->detector.config.kind, DetectorKind::Lstm);
        QCOMPARE(model->labels, 8);
        QCOMPARE(c->session()->modelVersions().size(), versionsBefore + 2);
        // Entropy orders the unlabeled non-audit trajectories by U, the
        // audit ones take their places among them; the labeled ones follow, and every row says
        // why it is where it is.
        QCOMPARE(model->ranking.strategy, SelectionStrategy::Entropy);
        double previous = std::numeric_limits<double>::infinity();
        bool labeledSeen = false;
        for (int row = 0; row < queue->proxy()->rowCount(); ++row) {
            const int index = queue->proxy()->index(row, 0).data(QueueModel::IndexRole).toInt();
            const double u = model->uncertainty[size_t(index)];
            QCOMPARE(queue->proxy()->index(row, QueueModel::RankColumn).data(QueueModel::SortRole).toInt(), row + 1);
            const QString why = queue->proxy()->index(row, QueueModel::RankColumn).data(Qt::ToolTipRole).toString();
            const bool labeled = why.startsWith(QLatin1String("labeled"));
            const bool audit = c->session()->isAudit(index);
            QCOMPARE(why.contains(QLatin1String("audit: drawn at random")), audit);
            QVERIFY2(labeled || audit || why.startsWith(QLatin1String("entropy")), qPrintable(why));
            QVERIFY2(!(labeledSeen && !labeled), "an unlabeled trajectory ranked below a labeled one");
            labeledSeen = labeledSeen || labeled;
            if (!labeled && !audit) {
                QVERIFY(u <= previous);
                previous = u;
            }
        }
        // The annotator is still where they were.
        QCOMPARE(queue->currentTrajectory(), chosen);
        QCOMPARE(c->currentTrajectory(), chosen);
        QCOMPARE(queue->view()->selectionModel()->currentIndex().data(QueueModel::IndexRole).toInt(), chosen);
    }

    void cancelKeepsThePreviousModel()
    {
        WorkbenchSettings::detectorKind().set(QStringLiteral("lstm"));
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(window.openDataset(m_path));
        WorkbenchController *c = window.controller();
        QTRY_VERIFY_WITH_TIMEOUT(c->session()->model() != nullptr, 120000);
        const auto before = c->session()->model();
        const size_t versions = c->session()->modelVersions().size();
        QSignalSpy ended(c, &WorkbenchController::trainingEnded);
        QSignalSpy progress(c, &WorkbenchController::trainingProgress);
        c->retrainNow();
        QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty(), 60000);
        c->cancelTraining();
        QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty(), 60000);
        QVERIFY(ended.first().first().toString().contains(QStringLiteral("cancelled")));
        QCOMPARE(c->session()->model(), before);
        QCOMPARE(c->session()->modelVersions().size(), versions);
    }
};

QTEST_MAIN(TestWorkbenchRetraining)
#include "tst_workbenchretraining.moc"
