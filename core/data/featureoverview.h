#pragma once

#include "principalcomponents.h"
#include "progress.h"
#include "trajectory.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <map>
#include <vector>

namespace failurespot {

class RolloutDataset;

// A dataset's representation over time on one set of axes: the leading principal components
// of its features, fitted once on rows sampled from every trajectory, and each trajectory's
// scores and named signals in the dataset's units. Fitting once per dataset is what makes two
// trajectories' pictures comparable (a per-trajectory PCA would choose new axes each time).

struct FeatureOverviewOptions
{
    int components = 8;       // principal components kept (the heatmap's rows)
    int maxSampleRows = 2000; // rows the components are fitted on, spread over every trajectory
    // Each feature scaled to unit variance over the dataset before the fit: for features in
    // mixed units (a plain file's positions, torques and actions), where the field with the
    // largest units would otherwise be every component. A policy's hidden state is one space
    // and keeps its own scale.
    bool standardizeColumns = false;
};

// The features and named signals of every trajectory, loaded once (rows are timestamps).
struct FeatureInputs
{
    QStringList signalNames;                               // DatasetInfo::signalNames
    std::vector<RowMatrixXf> features;                     // by dataset index, T x F (0 x 0 when missing)
    std::vector<std::map<QString, Eigen::VectorXf>> signals; // by dataset index
    std::vector<QString> problems;                         // by dataset index: why it has no features
};

// The mean and standard deviation of a signal over every timestamp of the dataset.
struct SignalScale
{
    double mean = 0.0;
    double sd = 0.0;
};

// One trajectory on the dataset's axes, t = 0 .. T-1.
struct FeatureTrack
{
    RowMatrixXf components;                    // T x k, standardizedScores on the dataset's components
    std::vector<Eigen::VectorXf> signals;      // per FeatureOverview::signalNames: raw values (empty when absent)
    std::vector<Eigen::VectorXf> signalScores; // the same, (value - mean) / sd of the dataset; 0 when sd is 0
    QString problem;                           // non-empty: why this trajectory has no track

    int length() const { return int(components.rows()); }
};

struct FeatureOverview
{
    PrincipalComponents components;
    QStringList signalNames;
    std::vector<SignalScale> signalScales;     // per signalNames
    std::vector<FeatureTrack> tracks;          // by dataset index
    int sampledTrajectories = 0;               // trajectories the fitted rows came from
    bool standardizedColumns = false;          // FeatureOverviewOptions::standardizeColumns
    // A symmetric bound, in standard deviations, that holds 99 % of the leading three
    // components' scores over the whole dataset: one y-range for every trajectory's line plot.
    double lineLimit = 3.0;
};

// Reads every trajectory's features and named signals. A trajectory that cannot be read keeps
// its problem and the others load. Throws Cancelled when `progress` returns false.
FeatureInputs loadFeatureInputs(const RolloutDataset &dataset, const ProgressCallback &progress = {});

// At most about `maxRows` rows, every trajectory contributing in proportion to its length at
// evenly spaced timestamps (its beginning, middle and end alike); all rows when they are fewer.
// `trajectories` receives how many trajectories contributed.
RowMatrixXf sampleFeatureRows(const std::vector<RowMatrixXf> &features, int maxRows, int *trajectories = nullptr);

// Fits the components on a sample and puts every trajectory and signal on the dataset's axes.
FeatureOverview summarizeFeatures(const FeatureInputs &inputs, const FeatureOverviewOptions &options = {});

// loadFeatureInputs, then summarizeFeatures: the job the workbench runs off the GUI thread.
// Features that are not the policy's (DatasetInfo::featureFields) are always standardized.
FeatureOverview buildFeatureOverview(const RolloutDataset &dataset, const FeatureOverviewOptions &options = {},
                                     const ProgressCallback &progress = {});

} // namespace failurespot
