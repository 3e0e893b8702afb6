#include "workbenchtestdata.h"

#include "actionregistry.h"
#include "componentplotview.h"
#include "featureheatmapview.h"
#include "featureoverviewloader.h"
#include "featurespanel.h"
#include "queuepanel.h"
#include "scorechartview.h"
#include "scorepanel.h"
#include "videopanel.h"
#include "workbenchactions.h"

#include "data/featureoverview.h"

#include <QAction>

using namespace failurespot;
using namespace failurespot::testing;

namespace {

// Where timestamp t is drawn, in window coordinates.
int heatmapX(WorkbenchWindow &window, double t)
{
    FeatureHeatmapView *heatmap = window.featuresPanel()->heatmap();
    return heatmap->mapTo(&window, QPoint(int(std::lround(heatmap->xOf(t))), 0)).x();
}

int chartX(WorkbenchWindow &window, double t)
{
    ScorePanel *score = window.scorePanel();
    return score->chartView()->viewport()->mapTo(&window, score->viewPositionOf(t, 0.5)).x();
}

} // namespace

// The features view in the real window: shown where the video would be for a file without
// frames, on the dataset's principal components, on the score chart's time axis.
class TestWorkbenchFeatures : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_frameless;
    QString m_withVideo;

    // The frameless file in a window of its own, ready (a label database per test).
    bool openFrameless(WorkbenchWindow &window, const QString &database)
    {
        showActive(window);
        return openAndWait(window, m_frameless, m_dir.filePath(database));
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(QStringLiteral("tst_workbenchfeatures"));
        QVERIFY(m_dir.isValid());
        // Hidden states, no frames: as the real pi0.5 RoboCasa files.
        m_frameless = simulate(m_dir, 1, 10, 16, 0);
        m_withVideo = simulate(m_dir, 1, 6);
    }

    void framelessFileShowsTheFeaturesView()
    {
        WorkbenchWindow window;
        QVERIFY(openFrameless(window, QStringLiteral("frameless.db")));
        FeaturesPanel *features = window.featuresPanel();
        QVERIFY(window.actions()->action(actions::viewFeatures)->isChecked());
        QVERIFY(features->isVisible());
        // The video's place still says why there is no picture, in a strip above the view.
        QCOMPARE(window.videoPanel()->overlayText(), QStringLiteral("No video in this file"));
        QVERIFY(window.videoPanel()->isStrip());
        QVERIFY(window.videoPanel()->height() < features->height());
        // Ready means the components are fitted and the trajectory is drawn.
        QVERIFY(features->hasTrack());
        const auto overview = window.controller()->featureOverviews()->overview();
        QVERIFY(overview);
        QCOMPARE(overview->components.count(), 8);
        QCOMPARE(overview->components.dimension(), 16);
        QCOMPARE(features->heatmap()->rowCount(), 8);
        QCOMPARE(features->plot()->lines().size(), size_t(3)); // the simulator records no named signals
        const int shown = window.controller()->currentTrajectory();
        QCOMPARE(features->trajectory(), shown);
        QCOMPARE(features->heatmap()->length(), window.controller()->timeAxis().timestampCount());
    }

    void cursorAndTimeAxisFollowTheScoreChart()
    {
        WorkbenchWindow window;
        QVERIFY(openFrameless(window, QStringLiteral("cursor.db")));
        WorkbenchController *c = window.controller();
        FeaturesPanel *features = window.featuresPanel();
        const int T = c->timeAxis().timestampCount();
        QVERIFY(T > 20);
        c->seekTimestamp(17);
        QCOMPARE(features->playhead(), 17.0);
        QCOMPARE(features->heatmap()->playhead(), window.scorePanel()->playhead());
        QVERIFY(features->readout().startsWith(QStringLiteral("t 17")));
        // Column t sits above the chart's t, zoomed or not.
        QTRY_VERIFY2(std::abs(heatmapX(window, 0) - chartX(window, 0)) <= 1,
                     qPrintable(QStringLiteral("heatmap %1, chart %2").arg(heatmapX(window, 0)).arg(chartX(window, 0))));
        QVERIFY2(std::abs(heatmapX(window, T - 1) - chartX(window, T - 1)) <= 1,
                 qPrintable(QStringLiteral("heatmap %1, chart %2").arg(heatmapX(window, T - 1)).arg(chartX(window, T - 1))));
        window.scorePanel()->setVisibleRange(5.0, 20.0);
        QCOMPARE(features->plot()->visibleRange(), std::make_pair(5.0, 20.0));
        QVERIFY(std::abs(heatmapX(window, 12) - chartX(window, 12)) <= 1);
        // A click on the heatmap moves the time, as a click on the chart does.
        FeatureHeatmapView *heatmap = features->heatmap();
        QTest::mouseClick(heatmap, Qt::LeftButton, {}, QPoint(int(std::lround(heatmap->xOf(9.0))), heatmap->height() / 2));
        QCOMPARE(c->currentTimestamp(), 9);
        QCOMPARE(window.scorePanel()->playhead(), 9.0);
        QCOMPARE(features->playhead(), 9.0);
    }

    void switchingTrajectoryRedrawsOnTheSameAxes()
    {
        WorkbenchWindow window;
        QVERIFY(openFrameless(window, QStringLiteral("switch.db")));
        WorkbenchController *c = window.controller();
        FeaturesPanel *features = window.featuresPanel();
        const auto overview = c->featureOverviews()->overview();
        const int first = c->currentTrajectory();
        int other = -1;
        for (int i : c->session()->audit().others)
            if (i != first && overview->tracks[size_t(i)].length() != overview->tracks[size_t(first)].length())
                other = i;
        QVERIFY(other >= 0);
        window.queuePanel()->selectTrajectory(other);
        QCOMPARE(c->currentTrajectory(), other);
        QCOMPARE(features->trajectory(), other);
        const FeatureTrack &track = overview->tracks[size_t(other)];
        QCOMPARE(features->heatmap()->length(), track.length());
        QCOMPARE(features->heatmap()->valueAt(3, 1), track.components(3, 1));
        QCOMPARE(features->plot()->lines()[0].values, Eigen::VectorXf(track.components.col(0)));
        QCOMPARE(features->playhead(), 0.0);
        // One fit per dataset, whichever trajectory is shown; reopening it fits nothing new.
        QCOMPARE(c->featureOverviews()->fitCount(), 1);
        QVERIFY(openAndWait(window, m_frameless, m_dir.filePath(QStringLiteral("switch.db"))));
        QCOMPARE(c->featureOverviews()->overview(), overview);
        QCOMPARE(c->featureOverviews()->fitCount(), 1);
    }

    void fileWithVideoHidesItUntilAsked()
    {
        WorkbenchWindow window;
        showActive(window);
        QVERIFY(openAndWait(window, m_withVideo, m_dir.filePath(QStringLiteral("video.db"))));
        QAction *toggle = window.actions()->action(actions::viewFeatures);
        FeaturesPanel *features = window.featuresPanel();
        QVERIFY(!toggle->isChecked());
        QVERIFY(features->isHidden());
        QVERIFY(!window.videoPanel()->isStrip());
        // Nothing is fitted for a view nobody looks at.
        QCOMPARE(window.controller()->featureOverviews()->fitCount(), 0);
        press(window, Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(toggle->isChecked());
        QVERIFY(features->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(features->hasTrack(), 30000);
        QCOMPARE(features->heatmap()->rowCount(), 8);
        // Beside the video, which keeps its frames and most of the room.
        QVERIFY(!window.videoPanel()->isStrip());
        QVERIFY(window.videoPanel()->displayedFrame() >= 0);
        QVERIFY(window.videoPanel()->height() > features->height());
        press(window, Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(features->isHidden());
    }
};

QTEST_MAIN(TestWorkbenchFeatures)
#include "tst_workbenchfeatures.moc"
