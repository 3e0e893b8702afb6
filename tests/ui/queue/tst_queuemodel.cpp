#include "queuefilterproxy.h"
#include "queuemodel.h"
#include "queuepanel.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>

#include <cmath>

using namespace failurespot;

namespace {

const double kNaN = std::nan("");

QueueRow makeRow(int index, int rank, double u)
{
    QueueRow r;
    r.index = index;
    r.key = QStringLiteral("traj_%1").arg(index);
    r.task = index % 2 ? QStringLiteral("open the drawer") : QStringLiteral("pick up the cube");
    r.policy = QStringLiteral("octo");
    r.success = index % 3 == 0;
    r.length = 100 + index;
    r.rank = rank;
    r.uncertainty = u;
    return r;
}

// Six trajectories ranked 1..6 by falling U, dataset indices 10..15.
std::vector<QueueRow> rankedRows()
{
    std::vector<QueueRow> rows;
    for (int i = 0; i < 6; ++i)
        rows.push_back(makeRow(10 + i, i + 1, 1.0 - 0.1 * i));
    return rows;
}

QStringList column(const QAbstractItemModel &model, int col)
{
    QStringList out;
    for (int r = 0; r < model.rowCount(); ++r)
        out << model.index(r, col).data().toString();
    return out;
}

int selectedDatasetIndex(const QueuePanel &panel)
{
    const QModelIndexList rows = panel.view()->selectionModel()->selectedRows();
    return rows.size() == 1 ? rows.first().data(QueueModel::IndexRole).toInt() : -1;
}

// A queue panel over its own model of rankedRows(), as the workbench wires the two.
struct RankedQueue
{
    RankedQueue()
    {
        model.setRows(rankedRows());
        panel.setModel(&model);
    }

    QueueModel model;
    QueuePanel panel;
};

} // namespace

class TestQueueModel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void modelAndProxyPassTester();
    void sameIdentityUpdatesOnlyChangedRows();
    void newIdentityResets();
    void updateRowMatchesByIndex();
    void display_data();
    void display();
    void sorting_data();
    void sorting();
    void filters_data();
    void filters();
    void panelKeepsCurrentThroughRerank();
    void panelUserClickEmitsOnce();
    void panelSelectNextFollowsDisplayOrder();
    void panelNextUnlabeledSkipsLabeled();
    void panelFilteredOutCurrentIsKept();
    void panelTaskComboFilledOnReset();
    void panelColumnsSurviveReset();
    void modesShowTheTaxonomysNames();
    void auditRowsAreMarked();
};

void TestQueueModel::auditRowsAreMarked()
{
    std::vector<QueueRow> rows = rankedRows();
    rows[3].audit = true;
    QueueModel model;
    model.setRows(rows);
    QCOMPARE(model.index(3, QueueModel::AuditColumn).data().toString(), QStringLiteral("audit"));
    QCOMPARE(model.index(3, QueueModel::AuditColumn).data(Qt::ToolTipRole).toString(),
             QStringLiteral("audit: drawn at random, never trained on, measures the detector"));
    QVERIFY(model.index(3, 0).data(QueueModel::AuditRole).toBool());
    QVERIFY(model.index(2, QueueModel::AuditColumn).data().toString().isEmpty());
    QVERIFY(!model.index(2, 0).data(QueueModel::AuditRole).toBool());
    // Sorting by the column brings the audit rows together, first.
    QueueFilterProxy proxy;
    proxy.setSourceModel(&model);
    proxy.sort(QueueModel::AuditColumn, Qt::AscendingOrder);
    QCOMPARE(proxy.index(0, 0).data(QueueModel::IndexRole).toInt(), 13);
    QCOMPARE(proxy.rowCount(), 6);
}

void TestQueueModel::modelAndProxyPassTester()
{
    QueueModel model;
    QAbstractItemModelTester modelTester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    QueueFilterProxy proxy;
    proxy.setSourceModel(&model);
    QAbstractItemModelTester proxyTester(&proxy, QAbstractItemModelTester::FailureReportingMode::Fatal);

    model.setRows(rankedRows());
    std::vector<QueueRow> reranked = rankedRows();
    for (QueueRow &r : reranked) {
        r.rank = 7 - r.rank;
        r.uncertainty = 0.1 * r.rank;
    }
    reranked[2].audit = true;
    model.setRows(reranked);
    std::vector<QueueRow> other = rankedRows();
    other.pop_back();
    other.front().index = 99;
    model.setRows(other);
    QueueRow changed = other[1];
    changed.status = AnnotationStatus::Labeled;
    model.updateRow(changed);

    proxy.setStatusFilter(AnnotationStatus::Labeled);
    proxy.setStatusFilter(std::nullopt);
    proxy.setTaskFilter(QStringLiteral("open the drawer"));
    proxy.setSearchText(QStringLiteral("traj_1"));
    proxy.setMode(QueueFilterProxy::Mode::Inspection);
    proxy.setDetectionFilter(DetectionOutcome::FalseAlarm);
    proxy.setDetectionFilter(std::nullopt);
    proxy.setSearchText({});
    proxy.setTaskFilter({});
    proxy.sort(QueueModel::UncertaintyColumn, Qt::DescendingOrder);
    model.setRows({});
    QCOMPARE(proxy.rowCount(), 0);
}

void TestQueueModel::sameIdentityUpdatesOnlyChangedRows()
{
    QueueModel model;
    model.setRows(rankedRows());
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);

    model.setRows(rankedRows());
    QCOMPARE(changed.count(), 0);

    std::vector<QueueRow> rows = rankedRows();
    rows[2].uncertainty = 0.01;
    rows[4].status = AnnotationStatus::Skipped;
    model.setRows(rows);
    QCOMPARE(reset.count(), 0);
    QCOMPARE(changed.count(), 2);
    QCOMPARE(changed.at(0).at(0).toModelIndex().row(), 2);
    QCOMPARE(changed.at(0).at(1).toModelIndex().row(), 2);
    QCOMPARE(changed.at(1).at(0).toModelIndex().row(), 4);
    QCOMPARE(model.row(2).uncertainty, 0.01);
    QCOMPARE(model.index(4, QueueModel::StatusColumn).data().toString(), QStringLiteral("skipped"));
}

void TestQueueModel::newIdentityResets()
{
    QueueModel model;
    model.setRows(rankedRows());
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    std::vector<QueueRow> rows = rankedRows();
    std::swap(rows[0], rows[1]); // same trajectories, different order: row numbers change
    model.setRows(rows);
    QCOMPARE(reset.count(), 1);
    QCOMPARE(model.rowOfIndex(11), 0);
    QCOMPARE(model.rowOfIndex(10), 1);
    QCOMPARE(model.rowOfIndex(42), -1);
}

void TestQueueModel::updateRowMatchesByIndex()
{
    QueueModel model;
    model.setRows(rankedRows());
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    QueueRow r = model.row(3);
    r.annotator = QStringLiteral("ana");
    r.status = AnnotationStatus::NeedsReview;
    model.updateRow(r);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.first().at(0).toModelIndex().row(), 3);
    QCOMPARE(model.index(3, QueueModel::AnnotatorColumn).data().toString(), QStringLiteral("ana"));
    QVERIFY(model.index(3, QueueModel::StatusColumn).data(Qt::DecorationRole).value<QColor>().isValid());

    model.updateRow(makeRow(77, 1, 0.5)); // not in the model
    QCOMPARE(changed.count(), 1);
    QCOMPARE(model.rows().size(), size_t(6));
}

void TestQueueModel::display_data()
{
    QTest::addColumn<double>("u");
    QTest::addColumn<std::optional<bool>>("success");
    QTest::addColumn<int>("onset");
    QTest::addColumn<QString>("uText");
    QTest::addColumn<QString>("successText");
    QTest::addColumn<QString>("onsetText");
    const QString dash = QStringLiteral("\u2014");
    QTest::newRow("known values") << 0.12345 << std::optional<bool>(true) << 17 << QStringLiteral("0.123")
                                  << QStringLiteral("yes") << QStringLiteral("17");
    QTest::newRow("failure") << 10.0 << std::optional<bool>(false) << 0 << QStringLiteral("10.000")
                             << QStringLiteral("no") << QStringLiteral("0");
    QTest::newRow("missing values") << kNaN << std::optional<bool>() << -1 << dash << QStringLiteral("?") << dash;
}

void TestQueueModel::display()
{
    QFETCH(double, u);
    QFETCH(std::optional<bool>, success);
    QFETCH(int, onset);
    QueueRow r = makeRow(1, 1, u);
    r.success = success;
    r.detectedOnset = onset;
    r.annotatedOnset = onset;
    QueueModel model;
    model.setRows({r});
    QTEST(model.index(0, QueueModel::UncertaintyColumn).data().toString(), "uText");
    QTEST(model.index(0, QueueModel::SuccessColumn).data().toString(), "successText");
    QTEST(model.index(0, QueueModel::DetectedOnsetColumn).data().toString(), "onsetText");
    QTEST(model.index(0, QueueModel::AnnotatedOnsetColumn).data().toString(), "onsetText");
    QCOMPARE(model.index(0, 0).data(QueueModel::KeyRole).toString(), r.key);
    QCOMPARE(model.index(0, QueueModel::TrajectoryColumn).data(Qt::ToolTipRole).toString(), r.task);
}

void TestQueueModel::sorting_data()
{
    QTest::addColumn<int>("sortColumn");
    QTest::addColumn<Qt::SortOrder>("order");
    QTest::addColumn<QStringList>("expected"); // keys in displayed order
    // traj_1: U 0.5, rank 2; traj_2: U 0.05, rank 0; traj_10: U 10, rank 10; traj_3: U NaN, rank 1
    const auto keys = [](std::initializer_list<int> ids) {
        QStringList out;
        for (int id : ids)
            out << QStringLiteral("traj_%1").arg(id);
        return out;
    };
    QTest::newRow("U ascending, NaN last") << int(QueueModel::UncertaintyColumn) << Qt::AscendingOrder << keys({2, 1, 10, 3});
    QTest::newRow("U descending, NaN last") << int(QueueModel::UncertaintyColumn) << Qt::DescendingOrder << keys({10, 1, 2, 3});
    QTest::newRow("rank ascending, unranked last") << int(QueueModel::RankColumn) << Qt::AscendingOrder << keys({3, 1, 10, 2});
    QTest::newRow("rank descending, unranked last") << int(QueueModel::RankColumn) << Qt::DescendingOrder << keys({10, 1, 3, 2});
    QTest::newRow("key natural order") << int(QueueModel::TrajectoryColumn) << Qt::AscendingOrder << keys({1, 2, 3, 10});
}

void TestQueueModel::sorting()
{
    QFETCH(int, sortColumn);
    QFETCH(Qt::SortOrder, order);
    QFETCH(QStringList, expected);
    std::vector<QueueRow> rows{makeRow(1, 2, 0.5), makeRow(2, 0, 0.05), makeRow(10, 10, 10.0), makeRow(3, 1, kNaN)};
    rows[0].key = QStringLiteral("Traj_1"); // case must not matter
    expected[expected.indexOf(QStringLiteral("traj_1"))] = QStringLiteral("Traj_1");
    QueueModel model;
    model.setRows(rows);
    QueueFilterProxy proxy;
    proxy.setSourceModel(&model);
    proxy.sort(sortColumn, order);
    QCOMPARE(column(proxy, QueueModel::TrajectoryColumn), expected);
}

void TestQueueModel::filters_data()
{
    QTest::addColumn<QueueFilterProxy::Mode>("mode");
    QTest::addColumn<int>("status"); // -1 = all
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("search");
    QTest::addColumn<int>("detection"); // -1 = all
    QTest::addColumn<int>("expected");
    using M = QueueFilterProxy::Mode;
    const int fa = int(DetectionOutcome::FalseAlarm);
    // 6 rows, traj_14 and traj_15 audit (in the queue like the rest); 11 and 13 labeled by ana;
    // 10, 11, 15 false alarms.
    QTest::newRow("queue shows every trajectory") << M::Queue << -1 << QString() << QString() << -1 << 6;
    QTest::newRow("inspection shows all") << M::Inspection << -1 << QString() << QString() << -1 << 6;
    QTest::newRow("status labeled") << M::Queue << int(AnnotationStatus::Labeled) << QString() << QString() << -1 << 2;
    QTest::newRow("status unlabeled") << M::Queue << int(AnnotationStatus::Unlabeled) << QString() << QString() << -1 << 4;
    QTest::newRow("task") << M::Inspection << -1 << QStringLiteral("open the drawer") << QString() << -1 << 3;
    QTest::newRow("search key") << M::Inspection << -1 << QString() << QStringLiteral("TRAJ_12") << -1 << 1;
    QTest::newRow("search task") << M::Queue << -1 << QString() << QStringLiteral("cube") << -1 << 3;
    QTest::newRow("search annotator") << M::Inspection << -1 << QString() << QStringLiteral("ana") << -1 << 2;
    QTest::newRow("detection in inspection") << M::Inspection << -1 << QString() << QString() << fa << 3;
    QTest::newRow("detection ignored in queue") << M::Queue << -1 << QString() << QString() << fa << 6;
    QTest::newRow("combined") << M::Inspection << int(AnnotationStatus::Labeled) << QString() << QString() << fa << 1;
}

void TestQueueModel::filters()
{
    QFETCH(QueueFilterProxy::Mode, mode);
    QFETCH(int, status);
    QFETCH(QString, task);
    QFETCH(QString, search);
    QFETCH(int, detection);
    std::vector<QueueRow> rows = rankedRows();
    rows[4].audit = rows[5].audit = true;
    rows[1].status = rows[3].status = AnnotationStatus::Labeled;
    rows[1].annotator = rows[3].annotator = QStringLiteral("ana");
    rows[0].detection = rows[1].detection = rows[5].detection = DetectionOutcome::FalseAlarm;
    QueueModel model;
    model.setRows(rows);
    QueueFilterProxy proxy;
    QAbstractItemModelTester tester(&proxy, QAbstractItemModelTester::FailureReportingMode::Fatal);
    proxy.setSourceModel(&model);
    proxy.setMode(mode);
    proxy.setStatusFilter(status < 0 ? std::nullopt : std::optional(AnnotationStatus(status)));
    proxy.setTaskFilter(task);
    proxy.setSearchText(search);
    proxy.setDetectionFilter(detection < 0 ? std::nullopt : std::optional(DetectionOutcome(detection)));
    QTEST(proxy.rowCount(), "expected");

    // Dynamic filtering: a status change moves a row in or out without touching the filters.
    if (status == int(AnnotationStatus::Labeled) && mode == QueueFilterProxy::Mode::Queue && detection < 0) {
        QueueRow r = model.row(0);
        r.status = AnnotationStatus::Labeled;
        model.updateRow(r);
        QCOMPARE(proxy.rowCount(), 3);
    }
}

void TestQueueModel::panelKeepsCurrentThroughRerank()
{
    RankedQueue q;
    q.panel.resize(900, 400);
    q.panel.show();
    QAbstractItemModelTester tester(q.panel.proxy(), QAbstractItemModelTester::FailureReportingMode::Fatal);

    q.panel.selectTrajectory(12); // rank 3, displayed row 2
    QCOMPARE(q.panel.currentTrajectory(), 12);
    QCOMPARE(q.panel.view()->currentIndex().row(), 2);
    QSignalSpy spy(&q.panel, &QueuePanel::currentTrajectoryChanged);
    QSignalSpy reset(q.panel.proxy(), &QAbstractItemModel::modelReset);

    std::vector<QueueRow> reranked = rankedRows();
    for (QueueRow &r : reranked) {
        r.rank = 7 - r.rank; // reverse the ranking
        r.uncertainty = 0.1 * (7 - r.rank);
    }
    q.model.setRows(reranked);

    QCOMPARE(reset.count(), 0);
    QCOMPARE(q.panel.currentTrajectory(), 12);
    QCOMPARE(spy.count(), 0);
    // Trajectory 12 now has rank 4 and is displayed in row 3.
    QCOMPARE(q.panel.view()->currentIndex().row(), 3);
    QCOMPARE(q.panel.view()->currentIndex().data(QueueModel::IndexRole).toInt(), 12);
    QCOMPARE(selectedDatasetIndex(q.panel), 12);

    q.panel.view()->sortByColumn(QueueModel::TrajectoryColumn, Qt::DescendingOrder);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(selectedDatasetIndex(q.panel), 12);
}

void TestQueueModel::panelUserClickEmitsOnce()
{
    RankedQueue q;
    q.panel.resize(900, 400);
    q.panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&q.panel));
    QSignalSpy spy(&q.panel, &QueuePanel::currentTrajectoryChanged);
    const QRect cell = q.panel.view()->visualRect(q.panel.proxy()->index(4, QueueModel::TrajectoryColumn));
    QTest::mouseClick(q.panel.view()->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.first().first().toInt(), 14);
    QTest::mouseClick(q.panel.view()->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(spy.count(), 1);
}

void TestQueueModel::panelSelectNextFollowsDisplayOrder()
{
    RankedQueue q;
    q.panel.view()->sortByColumn(QueueModel::UncertaintyColumn, Qt::AscendingOrder); // 15, 14, ..., 10
    QSignalSpy spy(&q.panel, &QueuePanel::currentTrajectoryChanged);

    QVERIFY(q.panel.selectNext()); // nothing current: the first displayed row
    QCOMPARE(q.panel.currentTrajectory(), 15);
    QVERIFY(q.panel.selectNext());
    QCOMPARE(q.panel.currentTrajectory(), 14);
    QVERIFY(q.panel.selectPrevious());
    QCOMPARE(q.panel.currentTrajectory(), 15);
    QVERIFY(!q.panel.selectPrevious());
    q.panel.selectTrajectory(10);
    QVERIFY(!q.panel.selectNext());
    QCOMPARE(q.panel.currentTrajectory(), 10);
    QCOMPARE(spy.count(), 4);
    QCOMPARE(spy.last().first().toInt(), 10);
}

void TestQueueModel::panelNextUnlabeledSkipsLabeled()
{
    std::vector<QueueRow> rows = rankedRows();
    rows[2].status = AnnotationStatus::Labeled; // 12
    rows[3].status = AnnotationStatus::Skipped; // 13
    rows[0].status = AnnotationStatus::Labeled; // 10
    QueueModel model;
    model.setRows(rows);
    QueuePanel panel;
    panel.setModel(&model);

    QCOMPARE(panel.nextUnlabeled(), 11); // no current: the first unlabeled from the top
    panel.selectTrajectory(11);
    QCOMPARE(panel.nextUnlabeled(), 14);
    panel.selectTrajectory(15);
    QCOMPARE(panel.nextUnlabeled(), 11); // wraps
    for (QueueRow &r : rows)
        r.status = AnnotationStatus::Labeled;
    model.setRows(rows);
    QCOMPARE(panel.nextUnlabeled(), -1);
}

void TestQueueModel::panelFilteredOutCurrentIsKept()
{
    RankedQueue q;
    q.panel.proxy()->setStatusFilter(AnnotationStatus::Unlabeled);
    q.panel.selectTrajectory(12);
    QSignalSpy spy(&q.panel, &QueuePanel::currentTrajectoryChanged);

    // Labeling the current trajectory drops it from the "unlabeled" view; the annotator is still
    // on it, and the view must not highlight a neighbour as if it were current.
    QueueRow r = q.model.row(q.model.rowOfIndex(12));
    r.status = AnnotationStatus::Labeled;
    q.model.updateRow(r);
    QCOMPARE(q.panel.proxy()->rowCount(), 5);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(q.panel.currentTrajectory(), 12);
    QCOMPARE(selectedDatasetIndex(q.panel), -1);
    QCOMPARE(q.panel.nextUnlabeled(), 10);

    q.panel.proxy()->setStatusFilter(std::nullopt);
    QCOMPARE(spy.count(), 0);
    QCOMPARE(selectedDatasetIndex(q.panel), 12);
}

void TestQueueModel::panelTaskComboFilledOnReset()
{
    QueueModel model;
    QueuePanel panel;
    panel.setModel(&model);
    auto *tasks = panel.findChild<QComboBox *>(QStringLiteral("taskFilter"));
    QVERIFY(tasks);
    QCOMPARE(tasks->count(), 1);
    model.setRows(rankedRows());
    QCOMPARE(tasks->count(), 3);
    tasks->setCurrentIndex(tasks->findData(QStringLiteral("open the drawer")));
    QCOMPARE(panel.proxy()->rowCount(), 3);

    auto *search = panel.findChild<QLineEdit *>(QStringLiteral("queueSearch"));
    QVERIFY(search);
    QCOMPARE(search->placeholderText(), QStringLiteral("Search trajectories"));
    search->setText(QStringLiteral("traj_11"));
    QCOMPARE(panel.proxy()->rowCount(), 1);
}

void TestQueueModel::panelColumnsSurviveReset()
{
    QueueModel model;
    QueuePanel panel; // mode set before any model: must still apply once columns exist
    panel.setMode(QueueFilterProxy::Mode::Queue);
    panel.setModel(&model);
    QHeaderView *header = panel.view()->horizontalHeader();
    QVERIFY(panel.view()->isColumnHidden(QueueModel::DetectionColumn));
    QVERIFY(!panel.view()->isColumnHidden(QueueModel::UncertaintyColumn));
    header->resizeSection(QueueModel::TrajectoryColumn, 321); // the user widens a column

    model.setRows(rankedRows()); // a reset
    QVERIFY(panel.view()->isColumnHidden(QueueModel::DetectionColumn));
    QCOMPARE(header->sectionSize(QueueModel::TrajectoryColumn), 321);

    panel.setMode(QueueFilterProxy::Mode::Inspection);
    QVERIFY(!panel.view()->isColumnHidden(QueueModel::DetectionColumn));
    QCOMPARE(panel.proxy()->rowCount(), 6);
}

// The mode column and the mode filter use the database's names; a rename reaches rows shown.
void TestQueueModel::modesShowTheTaxonomysNames()
{
    QueueModel model;
    QueuePanel panel;
    panel.setModel(&model);
    std::vector<QueueRow> rows = rankedRows();
    rows[0].mode = QStringLiteral("object-slip");
    rows[1].suggestedMode = QStringLiteral("swinging");
    model.setRows(rows);
    FailureTaxonomy taxonomy = FailureTaxonomy::builtIn();
    taxonomy.append({QStringLiteral("object-slip"), QStringLiteral("object slip"), QString(), 6, false});
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    panel.setTaxonomy(taxonomy);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(model.index(0, QueueModel::ModeColumn).data().toString(), QStringLiteral("object slip"));
    QCOMPARE(model.index(1, QueueModel::ModeColumn).data().toString(), QStringLiteral("large-amplitude motion (suggested)"));
    auto *filter = panel.findChild<QComboBox *>(QStringLiteral("modeFilter"));
    QVERIFY(filter);
    QCOMPARE(filter->count(), 7); // all modes + 6
    QCOMPARE(filter->itemText(6), QStringLiteral("object slip"));
    ModeDefinition swinging = *taxonomy.find(QStringLiteral("swinging"));
    swinging.retired = true; // a retired mode is no longer suggested
    taxonomy.replace(swinging);
    ModeDefinition renamed = *taxonomy.find(QStringLiteral("object-slip"));
    renamed.name = QStringLiteral("slip");
    renamed.retired = true;
    taxonomy.replace(renamed);
    panel.setTaxonomy(taxonomy);
    QCOMPARE(model.index(0, QueueModel::ModeColumn).data().toString(), QStringLiteral("slip"));
    QCOMPARE(filter->itemText(6), QStringLiteral("slip (retired)"));
    QCOMPARE(model.index(1, QueueModel::ModeColumn).data().toString(), QStringLiteral("\u2014")); // none
}

QTEST_MAIN(TestQueueModel)
#include "tst_queuemodel.moc"
