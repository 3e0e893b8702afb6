#include "playbackcontroller.h"

#include <QSignalSpy>
#include <QtTest>

using namespace failurespot;

class TestPlaybackController : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void seekClamps_data()
    {
        QTest::addColumn<int>("count");
        QTest::addColumn<int>("target");
        QTest::addColumn<int>("expected");
        QTest::newRow("inside") << 100 << 42 << 42;
        QTest::newRow("below zero") << 100 << -5 << 0;
        QTest::newRow("past the end") << 100 << 500 << 99;
        QTest::newRow("last frame") << 100 << 99 << 99;
        QTest::newRow("no frames") << 0 << 5 << 0;
    }

    void seekClamps()
    {
        QFETCH(int, count);
        QFETCH(int, target);
        QFETCH(int, expected);
        PlaybackController c;
        c.setFrameCount(count);
        c.seek(target);
        QCOMPARE(c.frame(), expected);
    }

    void frameChangedOnlyOnChange()
    {
        PlaybackController c;
        c.setFrameCount(50);
        QSignalSpy spy(&c, &PlaybackController::frameChanged);
        c.seek(5);
        c.seek(5);
        c.step(0);
        c.seek(-3); // clamps to 0: a change
        c.home();   // already at 0
        QCOMPARE(spy.count(), 2);
        QCOMPARE(spy.at(0).at(0).toInt(), 5);
        QCOMPARE(spy.at(1).at(0).toInt(), 0);
    }

    void stepHomeEnd()
    {
        PlaybackController c;
        c.setFrameCount(30);
        c.step(10);
        QCOMPARE(c.frame(), 10);
        c.step(-1);
        QCOMPARE(c.frame(), 9);
        c.step(100);
        QCOMPARE(c.frame(), 29);
        c.home();
        QCOMPARE(c.frame(), 0);
        c.step(-10);
        QCOMPARE(c.frame(), 0);
        c.end();
        QCOMPARE(c.frame(), 29);
        c.setFrameCount(10); // a shorter trajectory pulls the playhead in
        QCOMPARE(c.frame(), 9);
    }

    void speedPresets()
    {
        PlaybackController c;
        QCOMPARE(c.speed(), 1.0);
        QSignalSpy spy(&c, &PlaybackController::speedChanged);
        c.faster();
        QCOMPARE(c.speed(), 2.0);
        c.faster();
        QCOMPARE(c.speed(), 4.0);
        c.faster();
        QCOMPARE(c.speed(), 4.0);
        QCOMPARE(spy.count(), 2);
        for (double expected : {2.0, 1.0, 0.5, 0.25, 0.25}) {
            c.slower();
            QCOMPARE(c.speed(), expected);
        }
        c.setSpeed(1.5);
        c.faster();
        QCOMPARE(c.speed(), 2.0);
        c.setSpeed(1.5);
        c.slower();
        QCOMPARE(c.speed(), 1.0);
    }

    void speedClamps_data()
    {
        QTest::addColumn<double>("requested");
        QTest::addColumn<double>("expected");
        QTest::newRow("too slow") << 0.1 << 0.25;
        QTest::newRow("too fast") << 10.0 << 4.0;
        QTest::newRow("between presets") << 1.5 << 1.5;
        QTest::newRow("negative") << -2.0 << 0.25;
    }

    void speedClamps()
    {
        QFETCH(double, requested);
        QFETCH(double, expected);
        PlaybackController c;
        c.setSpeed(requested);
        QCOMPARE(c.speed(), expected);
    }

    void playAdvancesAndStopsAtTheEnd()
    {
        PlaybackController c;
        c.setFrameCount(40);
        c.setFramesPerSecond(100);
        c.setSpeed(4);
        QSignalSpy frames(&c, &PlaybackController::frameChanged);
        QSignalSpy playing(&c, &PlaybackController::playingChanged);
        c.play();
        QVERIFY(c.isPlaying());
        QTRY_VERIFY(!c.isPlaying());
        QCOMPARE(c.frame(), 39);
        QCOMPARE(playing.count(), 2);
        QCOMPARE(playing.at(0).at(0).toBool(), true);
        QCOMPARE(playing.at(1).at(0).toBool(), false);
        int previous = 0;
        for (const QList<QVariant> &args : std::as_const(frames)) {
            QVERIFY(args.at(0).toInt() > previous);
            previous = args.at(0).toInt();
        }
    }

    void playFromTheLastFrameRestarts()
    {
        PlaybackController c;
        c.setFrameCount(20);
        c.end();
        c.play();
        QVERIFY(c.isPlaying());
        QCOMPARE(c.frame(), 0);
    }

    void togglePlay()
    {
        PlaybackController c;
        c.setFrameCount(1000);
        c.togglePlay();
        QVERIFY(c.isPlaying());
        QTRY_VERIFY(c.frame() > 0);
        c.togglePlay();
        QVERIFY(!c.isPlaying());
        const int stopped = c.frame();
        QTest::qWait(150);
        QCOMPARE(c.frame(), stopped);
    }

    void playNeedsFrames()
    {
        PlaybackController c;
        c.play();
        QVERIFY(!c.isPlaying());
    }
};

QTEST_GUILESS_MAIN(TestPlaybackController)
#include "tst_playbackcontroller.moc"
