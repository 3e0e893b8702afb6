#include "fakedataset.h"
#include "frameimage.h"
#include "frameprefetcher.h"

#include "data/rolloutdataset.h"
#include "sim/rolloutsimulator.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace failurespot;

namespace {

bool hasFrames(const FramePrefetcher &p, int from, int to, int camera = 0)
{
    for (int f = from; f <= to; ++f) {
        if (!p.frame(camera, f))
            return false;
    }
    return true;
}

QStringList names(const char *list)
{
    return QString::fromLatin1(list).split(u',', Qt::SkipEmptyParts);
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
        const QImage expected = frameImage(m_dataset->frame(trajectory, frame));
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
            if (frameImage(m_dataset->frame(0, f)) != frameImage(m_dataset->frame(1, f)))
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
        QCOMPARE(*p.frame(probe), frameImage(m_dataset->frame(1, probe)));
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

    void everyCameraIsPrefetchedInStep_data()
    {
        QTest::addColumn<QStringList>("cameras");
        QTest::addColumn<int>("shown");
        QTest::newRow("default-camera fields only") << QStringList() << 1;
        QTest::newRow("two cameras") << names("agentview,eye_in_hand") << 2;
        QTest::newRow("four cameras") << names("a,b,c,d") << 4;
        QTest::newRow("five cameras: four decoded") << names("a,b,c,d,e") << 4;
    }

    void everyCameraIsPrefetchedInStep()
    {
        QFETCH(QStringList, cameras);
        QFETCH(int, shown);
        auto dataset = std::make_shared<FakeDataset>(1, 80, cameras);
        FramePrefetcher p;
        p.setDataset(dataset);
        p.setTrajectory(0);
        p.setPlayhead(30);
        QCOMPARE(p.cameraCount(), shown);
        if (!cameras.isEmpty())
            QCOMPARE(p.cameraNames(), cameras.mid(0, shown));
        for (int c = 0; c < shown; ++c) {
            // The same window around the playhead for every camera, each with its own pixels.
            QTRY_VERIFY(hasFrames(p, 30 - FramePrefetcher::backwardFrames, 30 + FramePrefetcher::forwardFrames, c));
            const QImage image = *p.frame(c, 31);
            const cv::Vec3b expected = FakeDataset::colour(0, 31, c);
            QCOMPARE(image.pixelColor(0, 0), QColor(expected[0], expected[1], expected[2]));
        }
        QVERIFY(!p.frame(shown, 31).has_value());
    }

    void primaryCameraIsDecodedFirstAtEachFrame_data()
    {
        QTest::addColumn<QString>("preferred");
        QTest::addColumn<int>("primary");
        QTest::newRow("no preference: the default camera") << QString() << 0;
        QTest::newRow("preferred second camera") << QStringLiteral("wrist") << 1;
        QTest::newRow("preferred camera absent") << QStringLiteral("side") << 0;
    }

    void primaryCameraIsDecodedFirstAtEachFrame()
    {
        QFETCH(QString, preferred);
        QFETCH(int, primary);
        auto dataset = std::make_shared<FakeDataset>(1, 60, names("agentview,wrist"));
        FramePrefetcher p;
        p.setDataset(dataset);
        p.setPreferredCamera(preferred);
        p.setTrajectory(0);
        QCOMPARE(p.primaryCamera(), primary);
        QTRY_VERIFY(hasFrames(p, 0, FramePrefetcher::forwardFrames, 1 - primary));
        const auto order = dataset->decodeOrder();
        QVERIFY(order.size() >= 4);
        QCOMPARE(order[0], std::make_pair(primary, 0));
        QCOMPARE(order[1], std::make_pair(1 - primary, 0));
        QCOMPARE(order[2], std::make_pair(primary, 1));
        QCOMPARE(order[3], std::make_pair(1 - primary, 1));
    }

    void nextCameraWrapsAndThePreferenceFollowsTrajectories()
    {
        auto three = std::make_shared<FakeDataset>(2, 30, names("a,b,c"));
        FramePrefetcher p;
        QSignalSpy changed(&p, &FramePrefetcher::primaryCameraChanged);
        p.setDataset(three);
        p.setTrajectory(0);
        p.nextCamera();
        QCOMPARE(p.primaryCamera(), 1);
        QCOMPARE(p.preferredCamera(), QStringLiteral("b"));
        QCOMPARE(changed.last(), (QList<QVariant>{1, QStringLiteral("b")}));
        p.nextCamera();
        p.nextCamera();
        QCOMPARE(p.primaryCamera(), 0);
        p.setPrimaryCamera(2);
        p.setTrajectory(1);
        QCOMPARE(p.primaryCamera(), 2);
        // A dataset without that camera shows its default one but keeps the preference.
        p.setDataset(std::make_shared<FakeDataset>(1, 30, names("a,b")));
        p.setTrajectory(0);
        QCOMPARE(p.primaryCamera(), 0);
        QCOMPARE(p.preferredCamera(), QStringLiteral("c"));
        p.setPrimaryCamera(5); // out of range: ignored
        QCOMPARE(p.primaryCamera(), 0);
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
