#include "componentplotview.h"
#include "featureheatmapview.h"
#include "featurespanel.h"

#include "data/featureoverview.h"

#include <QApplication>
#include <QComboBox>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <cmath>

using namespace failurespot;

namespace {

// A hand-made overview: four components, two signals, three trajectories (lengths 20, 30, 1)
// and a fourth that could not be read. Trajectory i's PC1 at t is i + t / 10 - 1, PC2 is its
// negative, and chunk_mse is 100 i + t.
std::shared_ptr<const FeatureOverview> makeOverview()
{
    auto o = std::make_shared<FeatureOverview>();
    o->components.mean = Eigen::VectorXf::Zero(6);
    o->components.components = RowMatrixXf::Identity(4, 6);
    o->components.variance = Eigen::Vector4f(4.0f, 2.0f, 1.0f, 0.5f);
    o->components.totalVariance = 10.0;
    o->components.sampleCount = 51;
    o->sampledTrajectories = 3;
    o->signalNames = {QStringLiteral("chunk_mse"), QStringLiteral("action_norm")};
    o->signalScales = {{50.0, 40.0}, {1.0, 0.5}};
    o->lineLimit = 2.5;
    for (int i = 0; i < 3; ++i) {
        const int T = i == 2 ? 1 : 20 + 10 * i;
        FeatureTrack track;
        track.components = RowMatrixXf::Zero(T, 4);
        Eigen::VectorXf mse(T), norm(T);
        for (int t = 0; t < T; ++t) {
            track.components(t, 0) = float(i) + float(t) / 10.0f - 1.0f;
            track.components(t, 1) = -track.components(t, 0);
            mse(t) = float(100 * i + t);
            norm(t) = 1.0f;
        }
        track.signals = {mse, norm};
        track.signalScores = {(mse.array() - 50.0f) / 40.0f, Eigen::VectorXf::Zero(T)};
        o->tracks.push_back(track);
    }
    FeatureTrack broken;
    broken.problem = QStringLiteral("vla/features: truncated");
    o->tracks.push_back(broken);
    return o;
}

struct Rig
{
    FeaturesPanel panel;
    Rig()
    {
        panel.resize(700, 320);
        panel.show();
        panel.setOverview(makeOverview());
        panel.showTrajectory(1);
    }
};

} // namespace

// The features view over one trajectory: the dataset's components as heatmap rows and lines,
// a named signal, the playhead and the shared time axis.
class TestFeaturesPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void heatmapHasOneRowPerComponent()
    {
        Rig rig;
        QVERIFY(rig.panel.hasTrack());
        FeatureHeatmapView *heatmap = rig.panel.heatmap();
        QCOMPARE(heatmap->rowCount(), 4);
        QCOMPARE(heatmap->rowLabels(), (QStringList{QStringLiteral("PC1"), QStringLiteral("PC2"), QStringLiteral("PC3"), QStringLiteral("PC4")}));
        QCOMPARE(heatmap->length(), 30);
        QCOMPARE(heatmap->valueAt(25, 0), 2.5f);
        // Diverging: above the mean red, below blue, at it near white.
        const QColor high = heatmap->colourAt(25, 0), low = heatmap->colourAt(25, 1), zero = heatmap->colourAt(0, 0);
        QVERIFY2(high.red() > high.blue() + 60, qPrintable(high.name()));
        QVERIFY2(low.blue() > low.red() + 60, qPrintable(low.name()));
        QVERIFY2(zero.lightness() > 230, qPrintable(zero.name()));
        QCOMPARE(rig.panel.description(), QStringLiteral("PC1\u20134 of the policy's features (6-d): 75 % of the variance \u00b7 fitted on 51 steps of 3 trajectories"));
    }

    void linePlotShowsThreeComponentsAndTheSignal()
    {
        Rig rig;
        ComponentPlotView *plot = rig.panel.plot();
        QCOMPARE(plot->lines().size(), size_t(4));
        QCOMPARE(plot->lines()[0].name, QStringLiteral("PC1"));
        QCOMPARE(plot->lines()[2].name, QStringLiteral("PC3"));
        QCOMPARE(plot->lines()[3].name, QStringLiteral("chunk_mse")); // the first signal by default
        QCOMPARE(plot->limit(), 2.5);
        QCOMPARE(plot->lines()[3].values(10), (110.0f - 50.0f) / 40.0f);
        // The y-range is the dataset's: a value beyond it sits at the edge.
        QCOMPARE(plot->yOf(10.0), plot->yOf(2.5));
        QVERIFY(plot->yOf(1.0) < plot->yOf(0.0));
    }

    void signalChoiceCyclesAndHoldsAcrossTrajectories()
    {
        Rig rig;
        auto *combo = rig.panel.findChild<QComboBox *>(QStringLiteral("signalCombo"));
        QVERIFY(combo && combo->isVisible());
        QCOMPARE(combo->count(), 3); // none and the two signals
        QCOMPARE(combo->focusPolicy(), Qt::NoFocus);
        rig.panel.nextSignal();
        QCOMPARE(rig.panel.signalName(), QStringLiteral("action_norm"));
        QCOMPARE(rig.panel.plot()->lines().back().name, QStringLiteral("action_norm"));
        rig.panel.nextSignal();
        QCOMPARE(rig.panel.signalName(), QString());
        QCOMPARE(rig.panel.plot()->lines().size(), size_t(3));
        rig.panel.nextSignal();
        QCOMPARE(rig.panel.signalName(), QStringLiteral("chunk_mse"));
        rig.panel.setSignalName(QStringLiteral("action_norm"));
        rig.panel.showTrajectory(0);
        QCOMPARE(rig.panel.signalName(), QStringLiteral("action_norm"));
        QCOMPARE(rig.panel.plot()->lines().back().name, QStringLiteral("action_norm"));
        rig.panel.setOverview(makeOverview()); // the same names in another dataset: kept too
        QCOMPARE(rig.panel.signalName(), QStringLiteral("action_norm"));
    }

    void playheadAndReadoutFollowTheTime()
    {
        Rig rig;
        rig.panel.setPlayhead(12.4);
        QCOMPARE(rig.panel.heatmap()->playhead(), 12.4);
        QCOMPARE(rig.panel.plot()->playhead(), 12.4);
        const QString readout = rig.panel.readout();
        QVERIFY2(readout.startsWith(QStringLiteral("t 12")), qPrintable(readout));
        QVERIFY2(readout.contains(QStringLiteral("PC1 <b>+1.20</b>")), qPrintable(readout));
        QVERIFY2(!readout.contains(QStringLiteral("chunk_mse")), qPrintable(readout));
        // The signal in its own units, beside its chooser.
        QCOMPARE(rig.panel.signalValue(), QStringLiteral("112"));
        rig.panel.setSignalName(QString());
        QCOMPARE(rig.panel.signalValue(), QString());
        rig.panel.showTrajectory(0);
        QCOMPARE(rig.panel.playhead(), 0.0);
        QVERIFY(rig.panel.readout().startsWith(QStringLiteral("t 0")));
    }

    void timeAxisIsTheOneGivenAndClicksSeek()
    {
        Rig rig;
        rig.panel.setPlotColumns(50, 650);
        rig.panel.setVisibleRange(0.0, 29.0);
        FeatureHeatmapView *heatmap = rig.panel.heatmap();
        // Columns are in the panel's coordinates, whatever the strips' place in it.
        const auto inPanel = [&](TimeStripView *view, double t) { return view->mapTo(&rig.panel, QPointF(view->xOf(t), 0.0)).x(); };
        QCOMPARE(inPanel(heatmap, 0.0), 50.0);
        QCOMPARE(inPanel(heatmap, 29.0), 650.0);
        QCOMPARE(inPanel(rig.panel.plot(), 29.0), 650.0);
        // Zoomed as the chart says: t = 10 .. 20 spans the same columns.
        rig.panel.setVisibleRange(10.0, 20.0);
        QCOMPARE(inPanel(heatmap, 15.0), 350.0);
        QSignalSpy seeks(&rig.panel, &FeaturesPanel::seekRequested);
        QTest::mouseClick(heatmap, Qt::LeftButton, {}, QPoint(int(heatmap->xOf(17.0)), heatmap->height() / 2));
        QCOMPARE(seeks.count(), 1);
        QCOMPARE(seeks.first().first().toInt(), 17);
        QSignalSpy zooms(&rig.panel, &FeaturesPanel::zoomRequested);
        QWheelEvent wheel(QPointF(rig.panel.plot()->xOf(12.0), 20), rig.panel.plot()->mapToGlobal(QPointF(rig.panel.plot()->xOf(12.0), 20)),
                          QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(rig.panel.plot(), &wheel);
        QCOMPARE(zooms.count(), 1);
        QCOMPARE(zooms.first().at(0).toDouble(), 12.0);
        QVERIFY(zooms.first().at(1).toDouble() < 1.0);
    }

    void messagesWhenThereIsNothingToDraw()
    {
        Rig rig;
        rig.panel.showTrajectory(3);
        QVERIFY(!rig.panel.hasTrack());
        QVERIFY(rig.panel.heatmap()->message().contains(QStringLiteral("truncated")));
        QCOMPARE(rig.panel.heatmap()->rowCount(), 0);
        rig.panel.showTrajectory(2); // one timestamp is still a trajectory
        QVERIFY(rig.panel.hasTrack());
        QCOMPARE(rig.panel.heatmap()->length(), 1);
        rig.panel.setLoading(2, 5);
        QVERIFY(!rig.panel.isSettled());
        QVERIFY(rig.panel.heatmap()->message().contains(QStringLiteral("2 of 5")));
        rig.panel.setFailed(QStringLiteral("cannot read the file"));
        QVERIFY(rig.panel.isSettled());
        QVERIFY(!rig.panel.hasTrack());
        QVERIFY(rig.panel.heatmap()->message().contains(QStringLiteral("cannot read the file")));
        QCOMPARE(rig.panel.plot()->lines().size(), size_t(0));
        QCOMPARE(rig.panel.plot()->length(), 0);
    }
};

QTEST_MAIN(TestFeaturesPanel)
#include "tst_featurespanel.moc"
