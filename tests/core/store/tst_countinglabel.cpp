#include "store/countinglabel.h"

#include <QTest>

using namespace failurespot;

namespace {

Annotation label(const QString &trajectory, const QString &annotator, AnnotationStatus status, std::optional<Outcome> outcome,
                 int minute, qint64 id)
{
    Annotation a;
    a.id = id;
    a.trajectory = trajectory;
    a.annotator = annotator;
    a.status = status;
    a.outcome = outcome;
    a.tDev = outcome == Outcome::Failure ? 10 + minute : -1;
    a.updated = QDateTime(QDate(2026, 12, 1), QTime(10, minute), Qt::UTC);
    return a;
}

} // namespace

// The one rule for which label counts, used by the workbench, the work assignment, the CLI's
// modes, the learning curves and Python: tested here once.
class TestCountingLabel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void statusDecides_data()
    {
        QTest::addColumn<int>("status");
        QTest::addColumn<bool>("withOutcome");
        QTest::addColumn<bool>("counts");
        QTest::newRow("labeled") << int(AnnotationStatus::Labeled) << true << true;
        QTest::newRow("needs review keeps counting") << int(AnnotationStatus::NeedsReview) << true << true;
        QTest::newRow("skipped") << int(AnnotationStatus::Skipped) << true << false;
        QTest::newRow("unclear") << int(AnnotationStatus::Unclear) << true << false;
        QTest::newRow("unlabeled") << int(AnnotationStatus::Unlabeled) << true << false;
        QTest::newRow("labeled without an outcome") << int(AnnotationStatus::Labeled) << false << false;
    }

    void statusDecides()
    {
        QFETCH(int, status);
        QFETCH(bool, withOutcome);
        QFETCH(bool, counts);
        const Annotation a = label(QStringLiteral("t"), QStringLiteral("ann"), AnnotationStatus(status),
                                   withOutcome ? std::optional<Outcome>(Outcome::Failure) : std::nullopt, 0, 1);
        QCOMPARE(labelCounts(a), counts);
    }

    void whoseLabelWins_data()
    {
        QTest::addColumn<QString>("viewer");
        QTest::addColumn<QString>("winner");
        // bob's label is the newest, ann's own is older, carl's is newest of all but skipped.
        QTest::newRow("anyone: the newest counting label") << QString() << QStringLiteral("bob");
        QTest::newRow("the viewer's own label wins") << QStringLiteral("ann") << QStringLiteral("ann");
        QTest::newRow("a viewer without a label: the newest") << QStringLiteral("dora") << QStringLiteral("bob");
        QTest::newRow("a viewer whose label does not count: the newest") << QStringLiteral("carl") << QStringLiteral("bob");
    }

    void whoseLabelWins()
    {
        QFETCH(QString, viewer);
        QFETCH(QString, winner);
        const std::vector<Annotation> all = {
            label(QStringLiteral("t1"), QStringLiteral("ann"), AnnotationStatus::Labeled, Outcome::Failure, 1, 1),
            label(QStringLiteral("t1"), QStringLiteral("bob"), AnnotationStatus::NeedsReview, Outcome::CleanSuccess, 5, 2),
            label(QStringLiteral("t1"), QStringLiteral("carl"), AnnotationStatus::Skipped, Outcome::Failure, 9, 3),
            label(QStringLiteral("t2"), QStringLiteral("carl"), AnnotationStatus::Unclear, std::nullopt, 2, 4),
        };
        const std::map<QString, Annotation> counting = countingLabels(all, viewer);
        QCOMPARE(counting.size(), size_t(1)); // t2 has no counting label
        QCOMPARE(counting.at(QStringLiteral("t1")).annotator, winner);
    }

    void tiesGoToTheEarlierWrite()
    {
        Annotation a = label(QStringLiteral("t"), QStringLiteral("ann"), AnnotationStatus::Labeled, Outcome::Failure, 3, 7);
        Annotation b = label(QStringLiteral("t"), QStringLiteral("bob"), AnnotationStatus::Labeled, Outcome::CleanSuccess, 3, 4);
        QCOMPARE(countingLabels({a, b}).at(QStringLiteral("t")).id, qint64(4));
        QCOMPARE(countingLabels({b, a}).at(QStringLiteral("t")).id, qint64(4)); // order does not matter
    }
};

QTEST_GUILESS_MAIN(TestCountingLabel)
#include "tst_countinglabel.moc"
