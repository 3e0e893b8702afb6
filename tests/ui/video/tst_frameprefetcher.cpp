#include "fakedataset.h"
#include "frameprefetcher.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace failurespot;

namespace {

QImage toQImage(const cv::Mat &mat)
{
    return QImage(mat.data, mat.cols, mat.rows, int(mat.step), QImage::Format_RGB888).copy();
}

bool hasFrames(const FramePrefetcher &p, int from, int to)
{
    for (int f = from; f <= to; ++f) {
        if (!p.frame(f))
            return false;
    }
    return true;
}

int cachedCount(const FramePrefetcher &p)
{
    int n = 0;
    for (int f = 0; f < p.frameCount(); ++f)
        n += p.frame(f).has_value();
    return n;
}

} // namespace

class TestFramePrefetcher : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::shared_ptr<const RolloutDataset> m_dataset;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const QString path = m_dir.filePath(QStringLiteral("frames.h5"));
        SimulationOptions o;
        o.tasks = 1;
        o.rolloutsPerTask = 2;
        o.featureDim = 8;
        o.frameSize = 64;
        RolloutSimulator(o).write(path);
        m_dataset = std::shared_ptr<const RolloutDataset>(openRolloutDataset(path));
        QCOMPARE(m_dataset->size(), 2);
        QVERIFY(m_dataset->frameCount(0) > 40);
        QVERIFY(m_dataset->frameCount(1) > 40);
    }

    void requestedFrameArrivesWithDatasetPixels_data()
    {
        QTest::addColumn<int>("trajectory");
        QTest::addColumn<int>("frame");
        QTest::newRow("first frame") << 0 << 0;
        QTest::newRow("middle frame") << 0 << 25;
        QTest::newRow("last frame") << 0 << -1;
        QTest::newRow("other trajectory") << 1 << 12;
    }

    void requestedFrameArrivesWithDatasetPixels()
    {
        QFETCH(int, trajectory);
        QFETCH(int, frame);
        FramePrefetcher p;
        QSignalSpy ready(&p, &FramePrefetcher::frameReady);
        p.setDataset(m_dataset);
        p.setTrajectory(trajectory);
        QCOMPARE(p.trajectory(), trajectory);
        QCOMPARE(p.frameCount(), m_dataset->frameCount(trajectory));
        if (frame < 0)
            frame = p.frameCount() - 1;
        p.setPlayhead(frame);

        QTRY_VERIFY(p.frame(frame).has_value());
        const QImage expected = toQImage(m_dataset->frame(trajectory, frame));
        QCOMPARE(*p.frame(frame), expected);
        QTRY_VERIFY(ready.contains(QList<QVariant>{trajectory, frame}));
    }

    void framesAroundThePlayheadArePrefetched()
    {
        FramePrefetcher p;
        p.setDataset(m_dataset);
        p.setTrajectory(0);
        const int playhead = 20;
        p.setPlayhead(playhead);
        const int last = std::min(p.frameCount() - 1, playhead + FramePrefetcher::forwardFrames);
        QTRY_VERIFY(hasFrames(p, playhead, last));
        QTRY_VERIFY(hasFrames(p, playhead - FramePrefetcher::backwardFrames, playhead));
        QTRY_VERIFY(p.frame(playhead - FramePrefetcher::bigStep).has_value());
        // Far from the playhead nothing is decoded on spec.
        QVERIFY(!p.frame(playhead + FramePrefetcher::forwardFrames + 5).has_value());
    }

    void cacheStaysBoundedAndKeepsFramesNearThePlayhead()
    {
        auto fake = std::make_shared<FakeDataset>(1, 400);
        FramePrefetcher p;
        p.setDataset(fake);
        p.setTrajectory(0);
        for (int playhead = 0; playhead <= 360; playhead += 30) {
            p.setPlayhead(playhead);
            QTRY_VERIFY(hasFrames(p, playhead, playhead + FramePrefetcher::forwardFrames));
        }
        QVERIFY(cachedCount(p) <= FramePrefetcher::cacheCapacity);
        QVERIFY(hasFrames(p, 360 - FramePrefetcher::backwardFrames, 360));
        QVERIFY(!p.frame(0).has_value());
    }

    void switchingTrajectoryDeliversOnlyTheNewOne()
    {
        // A frame where the two rollouts differ, so a stale image would be visible.
        const int count = std::min(m_dataset->frameCount(0), m_dataset->frameCount(1));
        int probe = -1;
        for (int f = 0; f < count && probe < 0; ++f) {
            if (toQImage(m_dataset->frame(0, f)) != toQImage(m_dataset->frame(1, f)))
                probe = f;
        }
        QVERIFY(probe >= 0);

        FramePrefetcher p;
        QSignalSpy ready(&p, &FramePrefetcher::frameReady);
        QSignalSpy changed(&p, &FramePrefetcher::trajectoryChanged);
        p.setDataset(m_dataset);
        p.setTrajectory(0);
        p.setPlayhead(probe);
        QTRY_VERIFY(p.frame(probe).has_value());

        p.setTrajectory(1);
        QCOMPARE(changed.count(), 3); // setDataset, 0, 1
        QCOMPARE(changed.last().at(0).toInt(), 1);
        ready.clear();
        p.setPlayhead(probe);
        QTRY_VERIFY(p.frame(probe).has_value());
        QCOMPARE(*p.frame(probe), toQImage(m_dataset->frame(1, probe)));
        QTRY_VERIFY(ready.contains(QList<QVariant>{1, probe}));
        for (const QList<QVariant> &args : std::as_const(ready))
            QCOMPARE(args.at(0).toInt(), 1);
    }

    void staleDecodeIsDroppedAfterSwitch()
    {
        // A decode of trajectory 0 is in flight when the switch happens; its result must
        // neither reach the cache nor be announced.
        auto fake = std::make_shared<FakeDataset>(2, 50);
        fake->hold = true;
        FramePrefetcher p;
        QSignalSpy ready(&p, &FramePrefetcher::frameReady);
        p.setDataset(fake);
        p.setTrajectory(0);
        QTRY_VERIFY(fake->inFlight > 0);
        p.setTrajectory(1);
        fake->hold = false;
        QTRY_VERIFY(p.frame(0).has_value());
        QCOMPARE(p.frame(0)->pixelColor(0, 0).green(), 50); // trajectory 1's colour
        QTRY_VERIFY(hasFrames(p, 0, 10));
        for (const QList<QVariant> &args : std::as_const(ready))
            QCOMPARE(args.at(0).toInt(), 1);
    }

    void failedFrameReportsTheDataError()
    {
        auto fake = std::make_shared<FakeDataset>(1, 50);
        fake->failFrame = 3;
        FramePrefetcher p;
        QSignalSpy failed(&p, &FramePrefetcher::frameFailed);
        p.setDataset(fake);
        p.setTrajectory(0);
        p.setPlayhead(3);
        QTRY_COMPARE(failed.count(), 1);
        QCOMPARE(failed.at(0).at(0).toInt(), 0);
        QCOMPARE(failed.at(0).at(1).toInt(), 3);
        const QString message = failed.at(0).at(2).toString();
        QVERIFY2(message.contains(QStringLiteral("corrupt frame 3")), qPrintable(message));
        QCOMPARE(p.failure(3), std::optional<QString>(message));
        // The failure does not stop the neighbours from being decoded, nor is it retried.
        QTRY_VERIFY(hasFrames(p, 4, 20));
        QCOMPARE(failed.count(), 1);
    }

    void neverDecodesOnTheGuiThread()
    {
        auto fake = std::make_shared<FakeDataset>(1, 50);
        FramePrefetcher p;
        p.setDataset(fake);
        p.setTrajectory(0);
        p.setPlayhead(5);
        QTRY_VERIFY(hasFrames(p, 5, 20));
        QVERIFY(!fake->decodedOn(QThread::currentThread()));
    }

    void destructionWhileDecodingIsClean()
    {
        auto fake = std::make_shared<FakeDataset>(1, 200);
        fake->delayMs = 30;
        int delivered = 0;
        int deliveredBeforeDestruction = 0;
        {
            auto p = std::make_unique<FramePrefetcher>();
            connect(p.get(), &FramePrefetcher::frameReady, this, [&delivered] { ++delivered; });
            p->setDataset(fake);
            p->setTrajectory(0);
            p->setPlayhead(100);
            QTRY_VERIFY(fake->inFlight > 0);
            deliveredBeforeDestruction = delivered;
        }
        // The destructor joined the decoder: nothing is running and nothing more arrives.
        QCOMPARE(fake->inFlight.load(), 0);
        const int decoded = fake->decoded;
        QTest::qWait(100);
        QCOMPARE(fake->decoded.load(), decoded);
        QCOMPARE(delivered, deliveredBeforeDestruction);
    }

    void noDatasetOrTrajectoryIsHarmless()
    {
        FramePrefetcher p;
        p.setTrajectory(3);
        QCOMPARE(p.trajectory(), -1);
        QCOMPARE(p.frameCount(), 0);
        p.setPlayhead(10);
        QVERIFY(!p.frame(0).has_value());
        p.setDataset(m_dataset);
        p.setTrajectory(99);
        QCOMPARE(p.trajectory(), -1);
    }
};

QTEST_MAIN(TestFramePrefetcher)
#include "tst_frameprefetcher.moc"
