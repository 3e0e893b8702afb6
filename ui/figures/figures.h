#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

#include <vector>

namespace failurespot {

// Plain structs, so the experiment runner fills them without including Qt Charts.
//
// All render functions must run on the thread that owns the QApplication. Qt Charts draws
// through widgets, so a QCoreApplication or QGuiApplication is not enough: the functions call
// ensureFigureApplication() and fail with an error when another application type already exists.
// Every function validates its input before touching the disk; on failure it returns false, sets
// *error (when given) and leaves no file behind (the PNG is written through QSaveFile).

// Creates a QApplication (on the offscreen platform unless QT_QPA_PLATFORM is set) when no
// application exists yet. Returns false when a non-widget application already exists.
bool ensureFigureApplication();

// Figures are laid out in logical pixels and saved at this device pixel ratio, so text and lines
// stay crisp when the PNG is scaled down to a paper column.
inline constexpr int kFigurePixelRatio = 2;
// Logical size of the tradeoff and heatmap figures; the PNG is kFigurePixelRatio times larger.
inline constexpr QSize kFigureSize{1200, 800};
// Logical size of the score-curve grid: two columns, one row per two curves.
QSize scoreCurvesFigureSize(int curveCount);

// One method's sweep over the conformal levels: entry i of each vector belongs to alphas[i].
// alphas may be empty (only used for the legend's alpha range); the other two must match.
// Non-finite points (no failure detected at that alpha) are skipped.
struct TradeoffSeries
{
    QString method;
    std::vector<double> detectedOnset;    // mean normalised detected onset, 0..1
    std::vector<double> balancedAccuracy; // timestamp balanced accuracy, 0..1
    std::vector<double> alphas;
};

// Balanced accuracy vs mean normalised detected onset, one marker line per method, and the mean
// annotated onset as a blue dashed vertical line (paper, fig:tradeoff).
bool renderTradeoffFigure(const std::vector<TradeoffSeries> &series, double meanAnnotatedOnset,
                          const QString &title, const QString &pngPath, QString *error);

// values[row][column]; NaN marks a missing cell (drawn grey). Row 0 is drawn at the top.
struct Heatmap
{
    QString title;
    QString rowAxis, columnAxis;
    QStringList rowLabels, columnLabels;
    std::vector<std::vector<double>> values;
};

// Cells on a green scale (darker = higher) with the value printed in each cell and a colour bar
// (paper, fig:data_scaling).
bool renderHeatmap(const Heatmap &h, const QString &pngPath, QString *error);

// One trajectory: failure score p_t and conformal band b_alpha(t) per timestep, onsets as
// timestep indices or -1 when absent.
struct ScoreCurve
{
    QString title;
    std::vector<double> scores;
    std::vector<double> band;
    int detectedOnset = -1;
    int annotatedOnset = -1;
};

// A grid of small charts, two columns (paper, fig:first_failure): p_t solid, b_alpha(t) black
// dotted, detected onset as a red circle on the curve, annotated onset as a black dashed line.
bool renderScoreCurves(const std::vector<ScoreCurve> &curves, const QString &pngPath,
                       QString *error);

// The failure modes of several policies (paper, fig:failure_modes). shares[i] of a policy belongs
// to modes[i]: that mode's fraction (0..1) of the policy's deviating trajectories.
struct ModeShares
{
    QString policy;
    std::vector<double> shares;
};

// A few frames of one representative trajectory after its onset, shown under the bars.
struct ModeFrameStrip
{
    QString caption;            // e.g. "repeated-grasp: pi0 traj_12, from t_dev = 40"
    std::vector<QImage> frames; // owning images (convert cv::Mat with .copy()); empty: no row
};

struct ModeBreakdown
{
    QString title;
    QStringList modes;                  // one bar (and legend entry) per mode
    std::vector<ModeShares> policies;   // one bar group per policy
    std::vector<ModeFrameStrip> strips; // in any number; those without frames are skipped
};

// Logical size of the breakdown figure: kFigureSize for the chart plus a row per strip that has
// frames (the PNG is kFigurePixelRatio times larger).
QSize modeBreakdownFigureSize(const ModeBreakdown &breakdown);

// Grouped bars, one group per policy and one bar per mode, in percent; frame strips underneath.
bool renderModeBreakdownFigure(const ModeBreakdown &breakdown, const QString &pngPath, QString *error);

// Grouped bars: one group per entry of `groups` (the modes), one bar per entry of `series`
// (methods or policies; the title says which). values[series][group]; NaN = no value (no bar).
// Logical size kFigureSize.
struct GroupedBars
{
    QString title;
    QString valueAxis;
    QStringList groups;
    QStringList series;
    std::vector<std::vector<double>> values;
};

bool renderModeDelayFigure(const GroupedBars &bars, const QString &pngPath, QString *error);

// One strategy's learning curve: the mean over seeds per round and the 95 % interval's
// half-width (NaN: no interval drawn at that round). All three vectors have the same length.
struct LearningCurveSeries
{
    QString strategy;
    std::vector<double> labels;
    std::vector<double> mean;
    std::vector<double> halfWidth;
};

// AUROC against labels, one line per strategy with its interval as a translucent band
// (docs/results.md, "Label efficiency").
// `xTitle` names the budget axis (labels, or annotator-minutes).
bool renderLearningCurves(const std::vector<LearningCurveSeries> &series, const QString &title, const QString &yTitle,
                          const QString &pngPath, QString *error,
                          const QString &xTitle = QStringLiteral("Labeled trajectories (audit included)"));

} // namespace failurespot
