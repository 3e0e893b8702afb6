// Mouse navigation on the score chart: seeking by click and drag, wheel zoom and pan. The view
// is driven through a ScorePanel because the panel is what builds its chart and axes.
#include "scorepaneltest.h"
#include "scoretestcurves.h"

#include <QSignalSpy>
#include <QtTest>

using namespace failurespot;
using namespace failurespot::testing;

class TestScoreChartView : public ScorePanelTest
{
    Q_OBJECT

private Q_SLOTS:
    void clickSeeks_data();
    void clickSeeks();
    void dragSeeksToReleasePosition();
    void clickOutsidePlotAreaDoesNothing();
    void clickWithoutTrajectoryDoesNothing();
    void wheelZoomsAroundCursorAndDoubleClickResets();
    void shiftWheelPans();
};

void TestScoreChartView::clickSeeks_data()
{
    QTest::addColumn<int>("t");
    QTest::newRow("first timestamp") << 0;
    QTest::newRow("early") << 3;
    QTest::newRow("middle") << 50;
    QTest::newRow("late") << 98;
    QTest::newRow("last timestamp") << 99;
}

void TestScoreChartView::clickSeeks()
{
    QFETCH(int, t);
    m_panel->setCurves(rampCurves(100));
    QSignalSpy spy(m_panel, &ScorePanel::seekRequested);
    QTest::mouseClick(m_panel->chartView()->viewport(), Qt::LeftButton, {},
                      m_panel->viewPositionOf(t, 0.5));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), t);
}

void TestScoreChartView::dragSeeksToReleasePosition()
{
    m_panel->setCurves(rampCurves(100));
    QSignalSpy spy(m_panel, &ScorePanel::seekRequested);
    QWidget *viewport = m_panel->chartView()->viewport();
    QTest::mousePress(viewport, Qt::LeftButton, {}, m_panel->viewPositionOf(10, 0.5));
    QTest::mouseMove(viewport, m_panel->viewPositionOf(20, 0.5));
    QTest::mouseMove(viewport, m_panel->viewPositionOf(30, 0.5));
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, m_panel->viewPositionOf(40, 0.5));

    QList<int> seeks;
    for (const QList<QVariant> &args : std::as_const(spy))
        seeks.append(args.at(0).toInt());
    QCOMPARE(seeks, QList<int>({10, 20, 30, 40}));

    // After the release, moving the mouse no longer scrubs.
    QTest::mouseMove(viewport, m_panel->viewPositionOf(60, 0.5));
    QCOMPARE(spy.count(), 4);
}

void TestScoreChartView::clickOutsidePlotAreaDoesNothing()
{
    m_panel->setCurves(rampCurves(100));
    QSignalSpy spy(m_panel, &ScorePanel::seekRequested);
    QWidget *viewport = m_panel->chartView()->viewport();
    const QPoint middle = m_panel->viewPositionOf(50, 0.5);
    // Left of the y axis and below the x axis' labels.
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(2, middle.y()));
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(middle.x(), viewport->height() - 2));
    QCOMPARE(spy.count(), 0);
}

void TestScoreChartView::clickWithoutTrajectoryDoesNothing()
{
    QSignalSpy spy(m_panel, &ScorePanel::seekRequested);
    QWidget *viewport = m_panel->chartView()->viewport();
    QTest::mouseClick(viewport, Qt::LeftButton, {}, viewport->rect().center());

    m_panel->setCurves(rampCurves(100));
    const QPoint pos = m_panel->viewPositionOf(50, 0.5);
    m_panel->clear();
    QTest::mouseClick(viewport, Qt::LeftButton, {}, pos);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(m_panel->length(), 0);
}

void TestScoreChartView::wheelZoomsAroundCursorAndDoubleClickResets()
{
    m_panel->setCurves(rampCurves(1000));
    QWidget *viewport = m_panel->chartView()->viewport();
    const QPoint cursor = m_panel->viewPositionOf(300, 0.5);
    sendWheel(viewport, cursor, QPoint(0, 120));
    auto [from, to] = m_panel->visibleRange();
    QVERIFY(to - from < 999.0);
    // The timestamp under the cursor stays under the cursor (within a pixel's worth).
    QVERIFY(qAbs(m_panel->viewPositionOf(300, 0.5).x() - cursor.x()) <= 1);

    for (int i = 0; i < 40; ++i)
        sendWheel(viewport, cursor, QPoint(0, 120));
    std::tie(from, to) = m_panel->visibleRange();
    QCOMPARE(to - from, ScoreChartView::MinimumSpan);
    QVERIFY(from <= 300.0 && 300.0 <= to);

    for (int i = 0; i < 80; ++i)
        sendWheel(viewport, cursor, QPoint(0, -120));
    QCOMPARE(m_panel->visibleRange(), std::make_pair(0.0, 999.0));

    m_panel->setVisibleRange(100.0, 200.0);
    QTest::mouseDClick(viewport, Qt::LeftButton, {}, m_panel->viewPositionOf(150, 0.5));
    QCOMPARE(m_panel->visibleRange(), std::make_pair(0.0, 999.0));
}

void TestScoreChartView::shiftWheelPans()
{
    m_panel->setCurves(rampCurves(1000));
    m_panel->setVisibleRange(100.0, 200.0);
    QWidget *viewport = m_panel->chartView()->viewport();
    const QPoint cursor = m_panel->viewPositionOf(150, 0.5);
    sendWheel(viewport, cursor, QPoint(0, -120), Qt::ShiftModifier);
    auto [from, to] = m_panel->visibleRange();
    QVERIFY(from > 100.0);
    QCOMPARE(to - from, 100.0);

    sendWheel(viewport, cursor, QPoint(240, 0));
    const auto [backFrom, backTo] = m_panel->visibleRange();
    QVERIFY(backFrom < from);
    QCOMPARE(backTo - backFrom, 100.0);

    // Panning stops at the start instead of leaving an empty stretch.
    for (int i = 0; i < 50; ++i)
        sendWheel(viewport, cursor, QPoint(120, 0));
    QCOMPARE(m_panel->visibleRange(), std::make_pair(0.0, 100.0));
}

QTEST_MAIN(TestScoreChartView)
#include "tst_scorechartview.moc"
