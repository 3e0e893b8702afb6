#include "eval/auroc.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

class TestAuroc : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void handComputed_data()
    {
        QTest::addColumn<std::vector<double>>("scores");
        QTest::addColumn<std::vector<int>>("labels");
        QTest::addColumn<double>("expected");
        QTest::newRow("perfect") << std::vector<double>{0.1, 0.2, 0.8, 0.9} << std::vector<int>{0, 0, 1, 1} << 1.0;
        QTest::newRow("inverted") << std::vector<double>{0.9, 0.8, 0.2, 0.1} << std::vector<int>{0, 0, 1, 1} << 0.0;
        // sklearn.metrics.roc_auc_score([0,0,1,1],[0.1,0.4,0.35,0.8]) = 0.75
        QTest::newRow("sklearn example") << std::vector<double>{0.1, 0.4, 0.35, 0.8} << std::vector<int>{0, 0, 1, 1} << 0.75;
        // all tied: every pair counts half
        QTest::newRow("all ties") << std::vector<double>{0.5, 0.5, 0.5} << std::vector<int>{0, 1, 1} << 0.5;
        // pairs (neg 0.3 vs pos 0.3) half, (neg 0.3 vs pos 0.7) one, (neg 0.1 vs both) one each: 3.5/4
        QTest::newRow("one tie") << std::vector<double>{0.1, 0.3, 0.3, 0.7} << std::vector<int>{0, 0, 1, 1} << 0.875;
    }
    void handComputed()
    {
        QFETCH(std::vector<double>, scores);
        QFETCH(std::vector<int>, labels);
        QFETCH(double, expected);
        QCOMPARE(auroc(scores, labels), expected);
    }
    void oneClassIsNaN()
    {
        QVERIFY(std::isnan(auroc({0.1, 0.2}, {1, 1})));
    }
};

QTEST_GUILESS_MAIN(TestAuroc)
#include "tst_auroc.moc"
