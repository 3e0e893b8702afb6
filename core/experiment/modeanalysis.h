#pragma once

#include "experiment/experimentmethods.h"
#include "modes/permodemetrics.h"

#include "data/progress.h"
#include "store/annotation.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <map>
#include <vector>

namespace failurespot {

class RolloutDataset;

struct ModeAnalysisOptions
{
    QStringList methods;                  // experiment methods; empty with no model: overallMethods()
    QString modelPath;                    // a trained detector (.fsdet) scored as one more method
    std::map<QString, Annotation> labels; // trajectory key -> a finished label; wins over ground truth
    double alpha = 0.1;                   // the band's significance level
    unsigned seed = 0;                    // split, discovery and training seed
    ExperimentOptions experiment;         // epochs and cancel flag; its seed is replaced by `seed`
};

// Where a trajectory's deviation, onset and mode came from.
enum class ModeSource { Label, GroundTruth, Outcome, Discovery };
QString modeSourceName(ModeSource source); // "label", "ground truth", "outcome", "discovery"

struct TrajectoryMode
{
    bool deviating = false;
    bool failed = false;
    int onset = -1;                     // t_dev, -1 unknown
    int recovery = -1;                  // t_rec, -1 none
    QString mode;                       // "" for a trajectory that did not deviate
    ModeSource source = ModeSource::Outcome;     // of deviating / onset
    ModeSource modeSource = ModeSource::Outcome; // of the mode (Discovery when suggested)
};

struct ModeCount
{
    QString mode;
    int count = 0;
    std::map<ModeSource, int> bySource;
};

struct ModeRepresentative
{
    QString mode;
    int trajectory = -1;   // dataset index
    QString key;
    int onset = -1;        // timestamp
    int onsetFrame = -1;   // env step (frame index) of the onset, -1 unknown
    int frameCount = 0;    // 0: the data has no frames
};

struct MethodModeResult
{
    QString method;
    bool applicable = true;
    QString note;
    std::vector<ModeMetrics> modes; // one per mode of the dataset, in ModeAnalysis::counts order
};

struct ModeAnalysis
{
    QString dataset;     // short name (datasetShortName)
    QString policy;
    QString path;
    int trajectories = 0;
    int deviating = 0;
    double alpha = 0.1;
    std::vector<TrajectoryMode> perTrajectory; // dataset order
    std::vector<ModeCount> counts;             // failureModeNames() order, then others by name
    int clusterCount = 0;
    QString criterion;
    double silhouette = 0.0;
    double purity = 0.0, adjustedRand = 0.0;   // against the known modes; NaN without any
    int clustered = 0, tagged = 0;
    QStringList clusterNames, clusterDescriptions;
    std::vector<ModeRepresentative> representatives; // one per entry of counts
    std::vector<MethodModeResult> methods;
    QStringList notes;
    // Display names of the modes from the label database's taxonomy (`modes --labels DB`);
    // modes not in it (and every mode without a database) use the built-in titles.
    std::map<QString, QString> modeNames;
};

// Per trajectory: a label wins, else the simulator's ground truth (gt_mode "none" = no mode),
// else the recorded outcome (failure = deviating, onset and mode unknown). Exposed for tests.
TrajectoryMode resolveTrajectoryMode(const TrajectoryInfo &info, const Annotation *label);

// The whole analysis of one dataset: modes (discovery fills the unknown ones), a representative
// per mode, and per method its per-mode detection at the band calibrated on seen-task
// successes (SAFE's linear quantile, as the experiment runner). Throws DataError, Cancelled.
ModeAnalysis analyseModes(const RolloutDataset &dataset, const ModeAnalysisOptions &options,
                          const ProgressCallback &progress = {});

// modeanalysisreport.cpp: NaN becomes null in JSON and "--" in markdown.
QJsonObject toJson(const ModeAnalysis &analysis);
QJsonObject modeAnalysesToJson(const std::vector<ModeAnalysis> &analyses);
QString renderModeMarkdown(const std::vector<ModeAnalysis> &analyses);

} // namespace failurespot
