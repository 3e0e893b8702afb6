#include "data/naturalorder.h"

#include <QTest>

using namespace failurespot;

class TestNaturalOrder : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void less_data()
    {
        QTest::addColumn<QString>("a");
        QTest::addColumn<QString>("b");
        QTest::addColumn<bool>("expected");
        QTest::newRow("2 before 10") << QStringLiteral("demo_2") << QStringLiteral("demo_10") << true;
        QTest::newRow("10 after 2") << QStringLiteral("demo_10") << QStringLiteral("demo_2") << false;
        QTest::newRow("no separator") << QStringLiteral("demo9") << QStringLiteral("demo10") << true;
        QTest::newRow("equal is not less") << QStringLiteral("demo_3") << QStringLiteral("demo_3") << false;
        QTest::newRow("leading zeros tie broken") << QStringLiteral("demo_01") << QStringLiteral("demo_1") << true;
        QTest::newRow("prefix first") << QStringLiteral("demo") << QStringLiteral("demo_1") << true;
        QTest::newRow("huge numbers") << QStringLiteral("t99999999999999999999") << QStringLiteral("t100000000000000000000") << true;
    }
    void less()
    {
        QFETCH(QString, a);
        QFETCH(QString, b);
        QFETCH(bool, expected);
        QCOMPARE(naturalLess(a, b), expected);
    }
    void sortsRealKeys()
    {
        QStringList keys = {QStringLiteral("demo_10"), QStringLiteral("demo1"), QStringLiteral("demo_2"),
                            QStringLiteral("demo_1"), QStringLiteral("demo2")};
        sortNaturally(keys);
        QCOMPARE(keys, (QStringList{QStringLiteral("demo1"), QStringLiteral("demo2"), QStringLiteral("demo_1"),
                                    QStringLiteral("demo_2"), QStringLiteral("demo_10")}));
    }
};

QTEST_GUILESS_MAIN(TestNaturalOrder)
#include "tst_naturalorder.moc"
