#include "eval/detectionoutcome.h"

#include <QTest>

using namespace failurespot;

Q_DECLARE_METATYPE(DetectionOutcome)

// The inspection mode's classes, by hand: tolerance 5 timestamps around the annotated onset.
class TestDetectionOutcome : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void classify_data()
    {
        QTest::addColumn<int>("failed"); // -1 unknown
        QTest::addColumn<int>("tDev");
        QTest::addColumn<int>("tau");
        QTest::addColumn<DetectionOutcome>("expected");
        QTest::newRow("no label") << -1 << -1 << 10 << DetectionOutcome::Unknown;
        QTest::newRow("quiet success") << 0 << -1 << -1 << DetectionOutcome::CorrectSilence;
        QTest::newRow("alarm on a success") << 0 << -1 << 12 << DetectionOutcome::FalseAlarm;
        QTest::newRow("silent failure") << 1 << 30 << -1 << DetectionOutcome::MissedFailure;
        QTest::newRow("early") << 1 << 30 << 24 << DetectionOutcome::EarlyOnset;
        QTest::newRow("early edge is on time") << 1 << 30 << 25 << DetectionOutcome::OnTime;
        QTest::newRow("late edge is on time") << 1 << 30 << 35 << DetectionOutcome::OnTime;
        QTest::newRow("late") << 1 << 30 << 36 << DetectionOutcome::LateOnset;
        QTest::newRow("failure without onset") << 1 << -1 << 3 << DetectionOutcome::OnTime;
    }
    void classify()
    {
        QFETCH(int, failed);
        QFETCH(int, tDev);
        QFETCH(int, tau);
        QFETCH(DetectionOutcome, expected);
        const std::optional<bool> f = failed < 0 ? std::nullopt : std::optional<bool>(failed == 1);
        QCOMPARE(classifyDetection(f, tDev, tau, 5), expected);
        QVERIFY(!detectionOutcomeName(expected).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestDetectionOutcome)
#include "tst_detectionoutcome.moc"
