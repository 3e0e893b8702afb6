#include "data/timeaxis.h"

#include <QTest>

using namespace failurespot;

// Frames (env steps) against timestamps (policy queries): labels are timestamps, the video
// shows frames, and a click on the chart must land on the frame the timestamp was taken at.
class TestTimeAxis : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void framesAndTimestamps_data()
    {
        QTest::addColumn<int>("frame");
        QTest::addColumn<int>("timestamp");
        QTest::addColumn<double>("position");
        // envStep = {0, 5, 10, 15}, 20 frames
        QTest::newRow("first frame") << 0 << 0 << 0.0;
        QTest::newRow("between queries") << 7 << 1 << 1.4;
        QTest::newRow("on a query") << 10 << 2 << 2.0;
        QTest::newRow("after the last query") << 19 << 3 << 3.0;
        QTest::newRow("beyond the end") << 40 << 3 << 3.0;
    }
    void framesAndTimestamps()
    {
        QFETCH(int, frame);
        QFETCH(int, timestamp);
        QFETCH(double, position);
        const TimeAxis axis({0, 5, 10, 15}, 4, 20);
        QCOMPARE(axis.timestampOfFrame(frame), timestamp);
        QCOMPARE(axis.positionOfFrame(frame), position);
        QCOMPARE(axis.frameOfTimestamp(axis.timestampOfFrame(frame)), std::min(15, frame - frame % 5));
    }

    void timestampsMapToTheirFrames()
    {
        const TimeAxis axis({2, 4, 9}, 3, 12);
        QCOMPARE(axis.frameOfTimestamp(0), 2);
        QCOMPARE(axis.frameOfTimestamp(2), 9);
        QCOMPARE(axis.frameOfTimestamp(7), 9);  // clamped
        QCOMPARE(axis.frameOfTimestamp(-3), 2); // clamped
        QCOMPARE(axis.timestampOfFrame(0), 0);  // before the first query: the first timestamp
        QVERIFY(axis.hasFrames());
    }

    void withoutFramesTheEnvStepsAreNavigated()
    {
        const TimeAxis axis({0, 3, 6}, 3, 0);
        QVERIFY(!axis.hasFrames());
        QCOMPARE(axis.frameCount(), 7);
        QCOMPARE(axis.timestampOfFrame(4), 1);
    }

    void withoutEnvStepsFramesAreTimestamps()
    {
        const TimeAxis axis({}, 8, 0);
        QCOMPARE(axis.frameCount(), 8);
        QCOMPARE(axis.timestampOfFrame(5), 5);
        QCOMPARE(axis.frameOfTimestamp(5), 5);
        const TimeAxis inconsistent({0, 1}, 5, 5); // wrong length: not trusted
        QCOMPARE(inconsistent.frameOfTimestamp(4), 4);
    }
};

QTEST_GUILESS_MAIN(TestTimeAxis)
#include "tst_timeaxis.moc"
