#pragma once

#include "store/labelstore.h"

#include <QList>
#include <QPointF>
#include <QStringList>
#include <QWidget>

#include <map>
#include <vector>

class QChartView;
class QComboBox;
class QLabel;
class QLineSeries;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;
class QValueAxis;

namespace failurespot {

// The detector's model versions with their learning curve, and the state of the active-learning
// loop: the running training job with a live validation curve, and the retrain/cancel buttons.
class ModelPanel : public QWidget
{
    Q_OBJECT

public:
    enum VersionColumn { IdColumn, CreatedColumn, KindColumn, PhaseColumn, LabelsColumn,
                         TimestampAurocColumn, TrajectoryAurocColumn, VersionColumnCount };
    // The learning curve's x axis: labels the detector was fine-tuned on, or the annotator time
    // behind them.
    enum class CurveAxis { Labels, Minutes };

    explicit ModelPanel(QWidget *parent = nullptr);

    // Metrics keys: "labels" (int), "annotator_seconds" (double, the minutes axis), "phase"
    // (string), "timestamp_auroc" and "trajectory_auroc" (double; missing or null = not
    // evaluated, shown as a dash and left out of the curve). `rescored` (version id -> timestamp
    // AUROC on today's audit labels) replaces a version's recorded value on the curve, so every
    // point is measured on the same labels; the table keeps what was recorded.
    void setVersions(const std::vector<ModelVersion> &versions, const std::map<qint64, double> &rescored = {});
    // The audit estimates, the stopping hint and the queue's order, as rich text.
    void setEstimatesText(const QString &text);
    QString estimatesText() const;
    // Random's expected timestamp AUROC for the same numbers of labels (x = labels; `byMinutes`
    // the same points at the drawn labels' annotator minutes), drawn dashed beside the learning
    // curve; `source` says where its labels came from. Empty hides it.
    void setRandomReference(const QList<QPointF> &points, const QString &source, const QList<QPointF> &byMinutes = {});
    void setCurveAxis(CurveAxis axis);
    CurveAxis curveAxis() const { return m_axis; }
    void setStatusText(const QString &text);
    // What the user must know about this model that is not an error: what the detector reads
    // when the file has no policy features, why no detector can be trained, a saved version
    // whose files are on another machine. Hidden when empty.
    void setNotices(const QStringList &notices);
    QString noticeText() const;

    void setTrainingRunning(bool running, const QString &phase);
    void setTrainingProgress(int epoch, int epochs, double validation);
    bool isTrainingRunning() const { return m_running; }

    QTableWidget *versionTable() const { return m_table; }
    QLineSeries *timestampAurocSeries() const { return m_timestampSeries; }
    QLineSeries *trajectoryAurocSeries() const { return m_trajectorySeries; }
    QLineSeries *randomReferenceSeries() const { return m_randomSeries; }
    QLineSeries *validationSeries() const { return m_liveSeries; }
    QComboBox *curveAxisChoice() const { return m_axisChoice; }
    QProgressBar *trainingProgressBar() const { return m_progress; }
    QPushButton *retrainButton() const { return m_retrain; }
    QPushButton *cancelButton() const { return m_cancel; }

Q_SIGNALS:
    void retrainRequested();
    void cancelRequested();

private:
    QWidget *buildTrainingBox();
    QChartView *buildLearningCurve();
    void flushLiveCurve();
    void fitCurveAxes();
    void showCurve();

    // Both axes' points, so the toggle redraws without the versions.
    struct CurvePoints
    {
        QList<QPointF> timestamp, trajectory, random;
    };
    CurvePoints m_byLabels, m_byMinutes;
    CurveAxis m_axis = CurveAxis::Labels;
    QString m_randomSource;

    QLabel *m_status = nullptr;
    QLabel *m_estimates = nullptr;
    QComboBox *m_axisChoice = nullptr;
    QLabel *m_notice = nullptr;
    QTableWidget *m_table = nullptr;
    QLineSeries *m_timestampSeries = nullptr;
    QLineSeries *m_trajectorySeries = nullptr;
    QLineSeries *m_randomSeries = nullptr;
    QValueAxis *m_curveX = nullptr;
    QValueAxis *m_curveY = nullptr;

    QLabel *m_phase = nullptr;
    QLabel *m_validation = nullptr;
    QProgressBar *m_progress = nullptr;
    QPushButton *m_retrain = nullptr;
    QPushButton *m_cancel = nullptr;
    QLineSeries *m_liveSeries = nullptr;
    QValueAxis *m_liveX = nullptr;
    QValueAxis *m_liveY = nullptr;
    QList<QPointF> m_livePoints;
    QTimer *m_liveTimer = nullptr; // coalesces epoch updates into at most ~10 redraws a second
    bool m_running = false;
};

} // namespace failurespot
