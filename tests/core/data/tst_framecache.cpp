#include "data/framecache.h"

#include <QTest>

using namespace failurespot;

class TestFrameCache : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void evictsLeastRecentlyUsed()
    {
        FrameCache cache(2);
        cache.insert(0, 1, cv::Mat(2, 2, CV_8UC3, cv::Scalar(1)));
        cache.insert(0, 2, cv::Mat(2, 2, CV_8UC3, cv::Scalar(2)));
        QVERIFY(cache.find(0, 1)); // touch 1, so 2 is now the oldest
        cache.insert(1, 1, cv::Mat(2, 2, CV_8UC3, cv::Scalar(3)));
        QCOMPARE(cache.size(), 2);
        QVERIFY(cache.find(0, 1));
        QVERIFY(!cache.find(0, 2));
        QCOMPARE(cache.find(1, 1)->at<cv::Vec3b>(0, 0)[0], 3);
    }
    void keysDoNotCollide()
    {
        FrameCache cache(8);
        cache.insert(1, 0, cv::Mat(1, 1, CV_8UC3, cv::Scalar(10)));
        cache.insert(0, 1, cv::Mat(1, 1, CV_8UC3, cv::Scalar(20)));
        QCOMPARE(cache.find(1, 0)->at<cv::Vec3b>(0, 0)[0], 10);
        QCOMPARE(cache.find(0, 1)->at<cv::Vec3b>(0, 0)[0], 20);
    }
    void camerasDoNotCollide_data()
    {
        QTest::addColumn<int>("trajectory");
        QTest::addColumn<int>("frame");
        QTest::newRow("first frame") << 0 << 0;
        QTest::newRow("large trajectory index") << 70000 << 20;
        QTest::newRow("frame beyond 16 bits") << 3 << 100000;
    }
    void camerasDoNotCollide()
    {
        QFETCH(int, trajectory);
        QFETCH(int, frame);
        FrameCache cache(8);
        for (int camera = 0; camera < 4; ++camera)
            cache.insert(trajectory, camera, frame, cv::Mat(1, 1, CV_8UC3, cv::Scalar(10 + camera)));
        QCOMPARE(cache.size(), 4);
        for (int camera = 0; camera < 4; ++camera)
            QCOMPARE(int(cache.find(trajectory, camera, frame)->at<cv::Vec3b>(0, 0)[0]), 10 + camera);
        // The two-index calls are camera 0.
        QCOMPARE(int(cache.find(trajectory, frame)->at<cv::Vec3b>(0, 0)[0]), 10);
        QVERIFY(!cache.find(trajectory + 1, 0, frame));
    }
    void shrinkingEvicts()
    {
        FrameCache cache(4);
        for (int i = 0; i < 4; ++i)
            cache.insert(0, i, cv::Mat(1, 1, CV_8UC3));
        cache.setCapacity(1);
        QCOMPARE(cache.size(), 1);
        QVERIFY(cache.find(0, 3));
    }
};

QTEST_GUILESS_MAIN(TestFrameCache)
#include "tst_framecache.moc"
