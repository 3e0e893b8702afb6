#include "scorepaneltest.h"
#include "scoretestcurves.h"

#include <QAreaSeries>
#include <QLegendMarker>
#include <QLineSeries>
#include <QSignalSpy>
#include <QXYSeries>
#include <QtTest>

using namespace failurespot;
using namespace failurespot::testing;

class TestScorePanel : public ScorePanelTest
{
    Q_OBJECT

private Q_SLOTS:
    void setCurvesFillsEverySeries();
    void alarmsAreWhereScoreReachesBand();
    void emptyVectorsHideTheirCurve_data();
    void emptyVectorsHideTheirCurve();
    void secondSetCurvesReplaces();
    void annotatedSegmentIsShaded_data();
    void annotatedSegmentIsShaded();
    void newTrajectoryDropsOldSegment();
    void playheadKeptInView_data();
    void playheadKeptInView();
    void zoomButtonsKeepPlayheadInView();
    void themeFollowsPalette();
    void clearLeavesAnEmptyChartWithAHint();
};

void TestScorePanel::setCurvesFillsEverySeries()
{
    m_panel->setCurves(rampCurves(250));
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Score).size(), 250);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Band).size(), 250);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::PseudoLabel).size(), 250);
    QCOMPARE(m_panel->seriesPointCount(QStringLiteral("band α=0.10")), 250);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Score).last(), QPointF(249.0, 1.0));
    QCOMPARE(m_panel->visibleRange(), std::make_pair(0.0, 249.0));
    QVERIFY(!m_panel->isCurveVisible(ScorePanel::Curve::Onset));
}

void TestScorePanel::alarmsAreWhereScoreReachesBand()
{
    const TrajectoryCurves curves = handMadeCurves();
    m_panel->setCurves(curves);
    QCOMPARE(m_panel->alarmCount(), 6);
    QList<QPointF> expected;
    for (int t : {2, 3, 4, 6, 7, 9})
        expected.append(QPointF(t, curves.scores[t]));
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Alarms), expected);

    const QString onsetName = QStringLiteral("τ = 2");
    QCOMPARE(m_panel->curveName(ScorePanel::Curve::Onset), onsetName);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Onset),
             QList<QPointF>({QPointF(2, 0), QPointF(2, 1)}));
    QVERIFY(seriesNamed(*m_panel, onsetName));
}

void TestScorePanel::emptyVectorsHideTheirCurve_data()
{
    QTest::addColumn<bool>("withScores");
    QTest::addColumn<bool>("withBand");
    QTest::addColumn<bool>("withPseudo");
    QTest::newRow("everything") << true << true << true;
    QTest::newRow("no band: no alarms") << true << false << true;
    QTest::newRow("no model: pseudo-label only") << false << false << true;
    QTest::newRow("no signals: no pseudo-label") << true << true << false;
}

void TestScorePanel::emptyVectorsHideTheirCurve()
{
    QFETCH(bool, withScores);
    QFETCH(bool, withBand);
    QFETCH(bool, withPseudo);
    TrajectoryCurves curves = handMadeCurves();
    if (!withScores)
        curves.scores.resize(0);
    if (!withBand)
        curves.band.resize(0);
    if (!withPseudo)
        curves.pseudoLabel.resize(0);
    m_panel->setCurves(curves);

    QCOMPARE(m_panel->isCurveVisible(ScorePanel::Curve::Score), withScores);
    QCOMPARE(m_panel->isCurveVisible(ScorePanel::Curve::Band), withBand);
    QCOMPARE(m_panel->isCurveVisible(ScorePanel::Curve::PseudoLabel), withPseudo);
    QCOMPARE(m_panel->isCurveVisible(ScorePanel::Curve::Alarms), withScores && withBand);
    QCOMPARE(m_panel->alarmCount(), withScores && withBand ? 6 : 0);

    // A hidden curve must not keep a legend entry that promises something on the chart.
    QChart *chart = m_panel->chartView()->chart();
    auto *band = seriesNamed(*m_panel, m_panel->curveName(ScorePanel::Curve::Band));
    QVERIFY(band);
    const auto markers = chart->legend()->markers(band);
    QCOMPARE(markers.size(), 1);
    QCOMPARE(markers.first()->isVisible(), withBand);
}

void TestScorePanel::secondSetCurvesReplaces()
{
    m_panel->setCurves(handMadeCurves());
    m_panel->setCurves(rampCurves(30, QStringLiteral("traj-b")));
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Score).size(), 30);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Band).size(), 30);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::PseudoLabel).size(), 30);
    // The ramp reaches the band 0.8 at t = ceil(0.8 * 29) = 24.
    QCOMPARE(m_panel->alarmCount(), 6);
    QVERIFY(!m_panel->isCurveVisible(ScorePanel::Curve::Onset));
    QCOMPARE(m_panel->visibleRange(), std::make_pair(0.0, 29.0));
}

void TestScorePanel::annotatedSegmentIsShaded_data()
{
    QTest::addColumn<int>("tDev");
    QTest::addColumn<int>("tRec");
    QTest::addColumn<bool>("shaded");
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::newRow("deviation and recovery") << 20 << 40 << true << 20 << 40;
    QTest::newRow("no recovery: to the end") << 20 << -1 << true << 20 << 99;
    QTest::newRow("recovery past the end") << 90 << 150 << true << 90 << 99;
    QTest::newRow("no deviation") << -1 << -1 << false << 0 << 0;
}

void TestScorePanel::annotatedSegmentIsShaded()
{
    QFETCH(int, tDev);
    QFETCH(int, tRec);
    QFETCH(bool, shaded);
    QFETCH(int, from);
    QFETCH(int, to);
    m_panel->setCurves(rampCurves(100));
    m_panel->setAnnotatedSegment(10, 15);
    m_panel->setAnnotatedSegment(tDev, tRec);

    auto *area = qobject_cast<QAreaSeries *>(
        seriesNamed(*m_panel, m_panel->curveName(ScorePanel::Curve::Segment)));
    QVERIFY(area);
    QCOMPARE(area->isVisible(), shaded);
    if (!shaded) {
        QVERIFY(area->upperSeries()->points().isEmpty());
        return;
    }
    QCOMPARE(area->upperSeries()->points(), QList<QPointF>({QPointF(from, 1), QPointF(to, 1)}));
    QCOMPARE(area->lowerSeries()->points(), QList<QPointF>({QPointF(from, 0), QPointF(to, 0)}));
}

void TestScorePanel::newTrajectoryDropsOldSegment()
{
    m_panel->setCurves(rampCurves(100));
    m_panel->setAnnotatedSegment(20, 40);
    // A refresh of the same trajectory (e.g. a retrained model) keeps the annotation.
    m_panel->setCurves(rampCurves(100));
    QVERIFY(m_panel->isCurveVisible(ScorePanel::Curve::Segment));
    m_panel->setCurves(rampCurves(100, QStringLiteral("traj-b")));
    QVERIFY(!m_panel->isCurveVisible(ScorePanel::Curve::Segment));
}

void TestScorePanel::playheadKeptInView_data()
{
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::addColumn<double>("playhead");
    QTest::newRow("forward past the right edge") << 0.0 << 20.0 << 50.0;
    QTest::newRow("back past the left edge") << 60.0 << 80.0 << 5.5;
    QTest::newRow("to the very end") << 0.0 << 20.0 << 99.0;
    QTest::newRow("already visible") << 30.0 << 60.0 << 45.0;
}

void TestScorePanel::playheadKeptInView()
{
    QFETCH(double, from);
    QFETCH(double, to);
    QFETCH(double, playhead);
    m_panel->setCurves(rampCurves(100));
    m_panel->setVisibleRange(from, to);
    QCOMPARE(m_panel->visibleRange(), std::make_pair(from, to));

    m_panel->setPlayhead(playhead);
    QCOMPARE(m_panel->playhead(), playhead);
    const auto [visibleFrom, visibleTo] = m_panel->visibleRange();
    QVERIFY2(visibleFrom <= playhead && playhead <= visibleTo,
             qPrintable(QStringLiteral("%1..%2").arg(visibleFrom).arg(visibleTo)));
    QCOMPARE(visibleTo - visibleFrom, to - from);
    QCOMPARE(m_panel->curvePoints(ScorePanel::Curve::Playhead),
             QList<QPointF>({QPointF(playhead, 0), QPointF(playhead, 1)}));
}

void TestScorePanel::zoomButtonsKeepPlayheadInView()
{
    m_panel->setCurves(rampCurves(1000));
    m_panel->setPlayhead(700.0);
    m_panel->zoomIn();
    auto [from, to] = m_panel->visibleRange();
    QCOMPARE(to - from, 999.0 / 2.0);
    QVERIFY(from <= 700.0 && 700.0 <= to);

    m_panel->setVisibleRange(0.0, 100.0);
    m_panel->zoomIn(); // the playhead is off screen here: zooming brings it back
    std::tie(from, to) = m_panel->visibleRange();
    QCOMPARE(to - from, 50.0);
    QVERIFY(from <= 700.0 && 700.0 <= to);

    m_panel->zoomOut();
    m_panel->zoomOut();
    std::tie(from, to) = m_panel->visibleRange();
    QCOMPARE(to - from, 200.0);
    QVERIFY(from <= 700.0 && 700.0 <= to);
}

void TestScorePanel::themeFollowsPalette()
{
    m_panel->setCurves(handMadeCurves());
    QChart *chart = m_panel->chartView()->chart();
    QPalette dark = m_panel->palette();
    dark.setColor(QPalette::Window, QColor(0x20, 0x20, 0x24));
    m_panel->setPalette(dark);
    QCOMPARE(chart->theme(), QChart::ChartThemeDark);
    auto *score = qobject_cast<QXYSeries *>(
        seriesNamed(*m_panel, m_panel->curveName(ScorePanel::Curve::Score)));
    QVERIFY(score);
    // Explicit colours survive the theme switch: the score stays light on the dark background.
    QVERIFY(score->pen().color().lightnessF() > 0.5);

    QPalette light = m_panel->palette();
    light.setColor(QPalette::Window, QColor(0xf4, 0xf4, 0xf4));
    m_panel->setPalette(light);
    QCOMPARE(chart->theme(), QChart::ChartThemeLight);
    QVERIFY(score->pen().color().lightnessF() < 0.5);
    // The playhead never gets a legend entry, whatever the theme did to the markers.
    auto *playhead = seriesNamed(*m_panel, m_panel->curveName(ScorePanel::Curve::Playhead));
    QVERIFY(playhead);
    QVERIFY(!chart->legend()->markers(playhead).first()->isVisible());
}

void TestScorePanel::clearLeavesAnEmptyChartWithAHint()
{
    m_panel->setCurves(handMadeCurves());
    m_panel->setAnnotatedSegment(2, 5);
    m_panel->setPlayhead(4);
    m_panel->clear();
    QCOMPARE(m_panel->length(), 0);
    for (auto curve : {ScorePanel::Curve::Score, ScorePanel::Curve::Band,
                       ScorePanel::Curve::PseudoLabel, ScorePanel::Curve::Alarms,
                       ScorePanel::Curve::Onset, ScorePanel::Curve::Segment,
                       ScorePanel::Curve::Playhead})
        QVERIFY(!m_panel->isCurveVisible(curve));
    QVERIFY(!m_panel->chartView()->chart()->title().isEmpty());

    m_panel->setCurves(handMadeCurves());
    QVERIFY(m_panel->chartView()->chart()->title().isEmpty());
}

QTEST_MAIN(TestScorePanel)
#include "tst_scorepanel.moc"
