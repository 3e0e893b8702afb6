#pragma once

#include "store/labelstore.h"

#include <QList>
#include <QPointF>
#include <QStringList>
#include <QWidget>

#include <vector>

class QChartView;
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

    explicit ModelPanel(QWidget *parent = nullptr);

    // Metrics keys: "labels" (int), "phase" (string), "timestamp_auroc" and "trajectory_auroc"
    // (double; missing or null = not evaluated, shown as a dash and left out of the curve).
    void setVersions(const std::vector<ModelVersion> &versions);
    void setHeldOutDescription(const QString &text);
    // Random's expected timestamp AUROC for the same numbers of labels (x = labels), drawn
    // dashed beside the learning curve; `source` says where its labels came from. Empty hides it.
    void setRandomReference(const QList<QPointF> &points, const QString &source);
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

    QLabel *m_status = nullptr;
    QLabel *m_heldOut = nullptr;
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
