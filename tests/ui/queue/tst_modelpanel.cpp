#include "modelpanel.h"

#include <QComboBox>
#include <QJsonObject>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

using namespace failurespot;

namespace {

ModelVersion version(qint64 id, const QString &phase, QJsonValue labels, QJsonValue timestamp, QJsonValue trajectory)
{
    ModelVersion v;
    v.id = id;
    v.kind = QStringLiteral("mlp");
    v.created = QDateTime(QDate(2024, 5, 1), QTime(12, 0), Qt::UTC).addSecs(id * 60);
    QJsonObject m;
    m.insert(QStringLiteral("phase"), phase);
    if (!labels.isUndefined())
        m.insert(QStringLiteral("labels"), labels);
    if (!timestamp.isUndefined())
        m.insert(QStringLiteral("timestamp_auroc"), timestamp);
    if (!trajectory.isUndefined())
        m.insert(QStringLiteral("trajectory_auroc"), trajectory);
    v.metrics = m;
    return v;
}

std::vector<ModelVersion> versions()
{
    const QString weak = QStringLiteral("weak pretraining");
    const QString fine = QStringLiteral("fine-tuning");
    return {
        version(1, weak, 0, 0.61, QJsonValue(QJsonValue::Null)), // trajectory AUROC not evaluated
        version(2, fine, 22, 0.72, 0.70),
        version(3, fine, 44, QJsonValue(QJsonValue::Undefined), 0.81), // timestamp AUROC missing
        version(4, fine, 66, 0.85, 0.88),
    };
}

} // namespace

class TestModelPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void versionsFillTable();
    void versionsFillLearningCurve();
    void randomReferenceIsADashedLineBesideIt();
    void curveShowsEitherAxis();
    void rescoredAurocsReplaceRecordedOnesOnTheCurve();
    void estimatesAreShownAsGiven();
    void trainingLossWithoutAValidationSet();
    void buttonsFollowTrainingState_data();
    void buttonsFollowTrainingState();
    void buttonsEmitSignals();
    void progressUpdatesBarAndLiveCurve();
};

void TestModelPanel::versionsFillTable()
{
    ModelPanel panel;
    panel.setVersions(versions());
    QTableWidget *table = panel.versionTable();
    QCOMPARE(table->rowCount(), 4);
    QCOMPARE(table->item(0, ModelPanel::IdColumn)->text(), QStringLiteral("1"));
    QCOMPARE(table->item(0, ModelPanel::PhaseColumn)->text(), QStringLiteral("weak pretraining"));
    QCOMPARE(table->item(0, ModelPanel::KindColumn)->text(), QStringLiteral("mlp"));
    QCOMPARE(table->item(0, ModelPanel::TrajectoryAurocColumn)->text(), QStringLiteral("\u2014"));
    QCOMPARE(table->item(1, ModelPanel::LabelsColumn)->text(), QStringLiteral("22"));
    QCOMPARE(table->item(1, ModelPanel::TimestampAurocColumn)->text(), QStringLiteral("0.720"));
    QCOMPARE(table->item(2, ModelPanel::TimestampAurocColumn)->text(), QStringLiteral("\u2014"));
    const QDateTime created = versions()[3].created.toLocalTime();
    QCOMPARE(table->item(3, ModelPanel::CreatedColumn)->text(), created.toString(QStringLiteral("yyyy-MM-dd HH:mm")));

    panel.setVersions({});
    QCOMPARE(table->rowCount(), 0);
}

void TestModelPanel::versionsFillLearningCurve()
{
    ModelPanel panel;
    panel.setVersions(versions());
    QLineSeries *timestamp = panel.timestampAurocSeries();
    QLineSeries *trajectory = panel.trajectoryAurocSeries();
    QCOMPARE(timestamp->count(), 3);
    QCOMPARE(trajectory->count(), 3);
    QCOMPARE(timestamp->at(0), QPointF(0, 0.61));
    QCOMPARE(timestamp->at(1), QPointF(22, 0.72));
    QCOMPARE(timestamp->at(2), QPointF(66, 0.85));
    QCOMPARE(trajectory->at(0), QPointF(22, 0.70));
    QCOMPARE(trajectory->at(1), QPointF(44, 0.81));

    // A second call replaces the curve rather than adding to it.
    panel.setVersions({versions()[1]});
    QCOMPARE(timestamp->count(), 1);
    QCOMPARE(trajectory->count(), 1);
}

void TestModelPanel::randomReferenceIsADashedLineBesideIt()
{
    ModelPanel panel;
    panel.setVersions(versions());
    QLineSeries *random = panel.randomReferenceSeries();
    QVERIFY(!random->isVisible());
    panel.setRandomReference({QPointF(10, 0.55), QPointF(66, 0.40)}, QStringLiteral("ground truth"));
    QVERIFY(random->isVisible());
    QCOMPARE(random->count(), 2);
    QCOMPARE(random->pen().style(), Qt::DashLine);
    QVERIFY(random->name().contains(QLatin1String("ground truth")));
    // The axis makes room for a reference below every version's AUROC.
    auto *y = qobject_cast<QValueAxis *>(random->attachedAxes().value(1));
    QVERIFY(y && y->min() <= 0.40);
    panel.setRandomReference({}, {});
    QVERIFY(!random->isVisible());
}

void TestModelPanel::curveShowsEitherAxis()
{
    std::vector<ModelVersion> v = versions();
    // Annotator time behind each version; version 3 was recorded before times were kept.
    v[0].metrics.insert(QStringLiteral("annotator_seconds"), 0.0);
    v[1].metrics.insert(QStringLiteral("annotator_seconds"), 600.0);
    v[3].metrics.insert(QStringLiteral("annotator_seconds"), 2400.0);
    ModelPanel panel;
    panel.setVersions(v);
    panel.setRandomReference({QPointF(22, 0.6)}, QStringLiteral("your labels"), {QPointF(12.5, 0.6)});
    QCOMPARE(panel.curveAxis(), ModelPanel::CurveAxis::Labels);
    QCOMPARE(panel.timestampAurocSeries()->at(1), QPointF(22, 0.72));

    QComboBox *axis = panel.curveAxisChoice();
    axis->setCurrentIndex(axis->findData(int(ModelPanel::CurveAxis::Minutes)));
    QCOMPARE(panel.curveAxis(), ModelPanel::CurveAxis::Minutes);
    QLineSeries *timestamp = panel.timestampAurocSeries();
    QCOMPARE(timestamp->count(), 3);
    QCOMPARE(timestamp->at(0), QPointF(0, 0.61));
    QCOMPARE(timestamp->at(1), QPointF(10, 0.72));
    QCOMPARE(timestamp->at(2), QPointF(40, 0.85));
    QCOMPARE(panel.trajectoryAurocSeries()->count(), 2); // version 3 has no minutes
    QCOMPARE(panel.randomReferenceSeries()->at(0), QPointF(12.5, 0.6));
    QVERIFY(panel.randomReferenceSeries()->name().contains(QLatin1String("your labels")));
    auto *x = qobject_cast<QValueAxis *>(timestamp->attachedAxes().value(0));
    QVERIFY(x && x->titleText() == QLatin1String("annotator minutes"));

    panel.setCurveAxis(ModelPanel::CurveAxis::Labels);
    QCOMPARE(axis->currentData().toInt(), int(ModelPanel::CurveAxis::Labels));
    QCOMPARE(timestamp->at(2), QPointF(66, 0.85));
}

void TestModelPanel::rescoredAurocsReplaceRecordedOnesOnTheCurve()
{
    ModelPanel panel;
    panel.setVersions(versions(), {{2, 0.66}, {3, 0.70}});
    QLineSeries *timestamp = panel.timestampAurocSeries();
    QCOMPARE(timestamp->count(), 4); // version 3 had none recorded, but has one today
    QCOMPARE(timestamp->at(1), QPointF(22, 0.66));
    QCOMPARE(timestamp->at(2), QPointF(44, 0.70));
    QCOMPARE(timestamp->at(3), QPointF(66, 0.85));
    // The table keeps what each version recorded.
    QCOMPARE(panel.versionTable()->item(1, ModelPanel::TimestampAurocColumn)->text(), QStringLiteral("0.720"));
}

void TestModelPanel::estimatesAreShownAsGiven()
{
    ModelPanel panel;
    panel.show();
    auto *label = panel.findChild<QLabel *>(QStringLiteral("auditEstimates"));
    QVERIFY(label && !label->isVisible());
    panel.setEstimatesText(QStringLiteral("<b>Audit estimates</b>: timestamp AUROC 0.80 [0.70, 0.88]"));
    QVERIFY(label->isVisible());
    QCOMPARE(panel.estimatesText(), label->text());
    panel.setEstimatesText({});
    QVERIFY(!label->isVisible());
}

void TestModelPanel::trainingLossWithoutAValidationSet()
{
    ModelPanel panel;
    panel.setTrainingRunning(true, QStringLiteral("fine-tuning"));
    panel.setTrainingProgress(1, 10, -0.4); // the trainer's -loss without a validation set
    auto *metric = panel.findChild<QLabel *>(QStringLiteral("validationMetric"));
    QCOMPARE(metric->text(), QStringLiteral("training loss 0.4000"));
    panel.setTrainingRunning(false, QString());
    QCOMPARE(panel.validationSeries()->at(0), QPointF(1, 0.4));
}

void TestModelPanel::buttonsFollowTrainingState_data()
{
    QTest::addColumn<bool>("running");
    QTest::newRow("running") << true;
    QTest::newRow("idle") << false;
}

void TestModelPanel::buttonsFollowTrainingState()
{
    QFETCH(bool, running);
    ModelPanel panel;
    panel.setTrainingRunning(!running, QStringLiteral("fine-tuning"));
    panel.setTrainingRunning(running, QStringLiteral("fine-tuning"));
    QCOMPARE(panel.retrainButton()->isEnabled(), !running);
    QCOMPARE(panel.cancelButton()->isEnabled(), running);
    QCOMPARE(panel.isTrainingRunning(), running);
    QCOMPARE(panel.findChild<QPushButton *>(QStringLiteral("retrainButton")), panel.retrainButton());
}

void TestModelPanel::buttonsEmitSignals()
{
    ModelPanel panel;
    QSignalSpy retrain(&panel, &ModelPanel::retrainRequested);
    QSignalSpy cancel(&panel, &ModelPanel::cancelRequested);
    QTest::mouseClick(panel.retrainButton(), Qt::LeftButton);
    QCOMPARE(retrain.count(), 1);
    QTest::mouseClick(panel.cancelButton(), Qt::LeftButton); // disabled while idle
    QCOMPARE(cancel.count(), 0);

    panel.setTrainingRunning(true, QStringLiteral("weak pretraining"));
    QTest::mouseClick(panel.retrainButton(), Qt::LeftButton);
    QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
    QCOMPARE(retrain.count(), 1);
    QCOMPARE(cancel.count(), 1);
}

void TestModelPanel::progressUpdatesBarAndLiveCurve()
{
    ModelPanel panel;
    panel.setTrainingRunning(true, QStringLiteral("fine-tuning"));
    for (int epoch = 1; epoch <= 5; ++epoch)
        panel.setTrainingProgress(epoch, 20, 0.5 + 0.05 * epoch);
    QProgressBar *bar = panel.trainingProgressBar();
    QCOMPARE(bar->maximum(), 20);
    QCOMPARE(bar->value(), 5);
    // The live curve is throttled: all five epochs arrive together in one later update.
    QTRY_COMPARE(panel.validationSeries()->count(), 5);
    QCOMPARE(panel.validationSeries()->at(4), QPointF(5, 0.75));

    panel.setTrainingProgress(6, 20, 0.8);
    panel.setTrainingRunning(false, QStringLiteral("fine-tuning"));
    QCOMPARE(panel.validationSeries()->count(), 6); // finishing flushes without waiting

    panel.setTrainingRunning(true, QStringLiteral("fine-tuning")); // a new run starts a new curve
    QCOMPARE(panel.validationSeries()->count(), 0);
    QCOMPARE(bar->value(), 0);
}

QTEST_MAIN(TestModelPanel)
#include "tst_modelpanel.moc"
