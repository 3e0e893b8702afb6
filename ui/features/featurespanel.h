#pragma once

#include <QStringList>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <utility>

class QComboBox;
class QLabel;

namespace failurespot {

class ColourScaleBar;
class ComponentPlotView;
class FeatureHeatmapView;
class TimeStripView;
struct FeatureOverview;

// What the policy's representation does over one trajectory, for files without video (and on
// request beside it): a heatmap of the leading principal components, standardized on the
// dataset, and a line plot of the first three with one of the trajectory's named signals. The
// components are the dataset's (FeatureOverview), so every trajectory is drawn on the same
// axes. The time axis follows the score chart's: the integrator passes its plot columns,
// visible range and the playhead; clicks, drags and the wheel come back as requests.
class FeaturesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit FeaturesPanel(QWidget *parent = nullptr);
    ~FeaturesPanel() override;

    // Where the features come from: empty for the policy's hidden states, else the per-step
    // fields a plain file's features are made of (DatasetInfo::featureFields).
    void setFeatureSource(const QStringList &fields);
    // While the dataset's components are being fitted: trajectories read so far.
    void setLoading(int done, int total);
    void setFailed(const QString &message);
    void setOverview(std::shared_ptr<const FeatureOverview> overview);
    // The trajectory at this dataset index (-1: none).
    void showTrajectory(int index);

    void setPlayhead(double t);
    void setVisibleRange(double from, double to);
    // The time axis's plot area in this panel's x coordinates (the score chart's, mapped here).
    void setPlotColumns(int left, int right);
    // The chart's time-axis ticks, drawn as the line plot's vertical grid.
    void setTimeTicks(const QList<double> &ticks);

    // The named signal drawn with the components ("" for none); nextSignal() cycles them.
    QString signalName() const;
    void setSignalName(const QString &name);
    void nextSignal();

    // For the window's readiness and for tests.
    bool isSettled() const { return !m_loading; }
    bool hasTrack() const;
    int trajectory() const { return m_index; }
    double playhead() const { return m_playhead; }
    FeatureHeatmapView *heatmap() const { return m_heatmap; }
    ComponentPlotView *plot() const { return m_plot; }
    // The header line (featuretext::description), the components' values at the cursor and
    // the signal's.
    QString description() const;
    QString readout() const;
    QString signalValue() const;

Q_SIGNALS:
    void seekRequested(int t);
    void zoomRequested(double anchor, double factor);
    void panRequested(double timestamps);
    void zoomResetRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    std::array<TimeStripView *, 2> strips() const;
    void fillSignalCombo();
    void refresh();
    void updateLines();
    void updateReadout();
    void showMessage(const QString &message);

    std::shared_ptr<const FeatureOverview> m_overview;
    QStringList m_fields;
    int m_index = -1;
    double m_playhead = 0.0;
    std::optional<std::pair<double, double>> m_range; // the chart's, once it says; else all of T
    bool m_loading = true;
    QString m_preferredSignal; // kept across trajectories and datasets with the same names
    bool m_signalChosen = false; // until the annotator picks one (or none), the first signal
    QLabel *m_description = nullptr;
    ColourScaleBar *m_scale = nullptr;
    FeatureHeatmapView *m_heatmap = nullptr;
    ComponentPlotView *m_plot = nullptr;
    QLabel *m_readout = nullptr;
    QLabel *m_signalSwatch = nullptr;
    QComboBox *m_signalCombo = nullptr;
    QLabel *m_signalValue = nullptr;
};

} // namespace failurespot
