#include "featureoverview.h"

#include "dataerror.h"
#include "rolloutdataset.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// Share of the plotted scores the line plot's range must hold: the rest (a spike at a failure,
// say) is drawn clipped at the edge rather than squeezing every other trajectory flat.
constexpr double kLineQuantile = 0.99;
constexpr int kLineComponents = 3;

SignalScale scaleOf(const std::vector<Eigen::VectorXf> &series)
{
    // Two passes in double: the signals of a few thousand timestamps, exact enough either way,
    // but a one-pass variance of values far from zero cancels badly.
    double sum = 0.0;
    long long n = 0;
    for (const Eigen::VectorXf &s : series)
        for (float v : s)
            if (std::isfinite(v)) {
                sum += v;
                ++n;
            }
    SignalScale scale;
    if (n == 0)
        return scale;
    scale.mean = sum / double(n);
    double squares = 0.0;
    for (const Eigen::VectorXf &s : series)
        for (float v : s)
            if (std::isfinite(v))
                squares += (v - scale.mean) * (v - scale.mean);
    scale.sd = n > 1 ? std::sqrt(squares / double(n - 1)) : 0.0;
    return scale;
}

Eigen::VectorXf standardized(const Eigen::VectorXf &values, const SignalScale &scale)
{
    if (!(scale.sd > 0.0))
        return values.unaryExpr([](float v) { return std::isfinite(v) ? 0.0f : v; });
    return values.unaryExpr([&](float v) { return float((v - scale.mean) / scale.sd); });
}

double lineLimitOf(const std::vector<FeatureTrack> &tracks, int components)
{
    std::vector<float> magnitudes;
    for (const FeatureTrack &track : tracks)
        for (int j = 0; j < std::min(components, kLineComponents); ++j)
            for (float v : track.components.col(j))
                magnitudes.push_back(std::abs(v));
    if (magnitudes.empty())
        return 3.0;
    const auto at = magnitudes.begin() + std::ptrdiff_t(kLineQuantile * double(magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), at, magnitudes.end());
    // Rounded up to half a standard deviation so the axis labels are round numbers.
    return std::clamp(std::ceil(double(*at) * 2.0) / 2.0, 1.0, 20.0);
}

// Every column of every trajectory minus the column's mean over all rows, over its standard
// deviation (columns without variance are only centred).
std::vector<RowMatrixXf> standardizedColumns(const std::vector<RowMatrixXf> &features, Eigen::Index width)
{
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(width), squares = Eigen::VectorXd::Zero(width);
    long long n = 0;
    for (const RowMatrixXf &f : features)
        if (f.cols() == width && f.rows() > 0) {
            sum += f.cast<double>().colwise().sum().transpose();
            n += f.rows();
        }
    const Eigen::VectorXd mean = n > 0 ? Eigen::VectorXd(sum / double(n)) : sum;
    for (const RowMatrixXf &f : features)
        if (f.cols() == width && f.rows() > 0)
            squares += (f.cast<double>().rowwise() - mean.transpose()).colwise().squaredNorm().transpose();
    Eigen::VectorXd sd = n > 1 ? Eigen::VectorXd((squares / double(n - 1)).cwiseSqrt()) : Eigen::VectorXd::Ones(width);
    sd = sd.unaryExpr([](double v) { return v > 0.0 ? v : 1.0; });
    std::vector<RowMatrixXf> out;
    out.reserve(features.size());
    for (const RowMatrixXf &f : features)
        out.push_back(f.cols() == width ? RowMatrixXf(((f.cast<double>().rowwise() - mean.transpose()).array().rowwise()
                                                       / sd.transpose().array()).cast<float>())
                                        : f);
    return out;
}

} // namespace

FeatureInputs loadFeatureInputs(const RolloutDataset &dataset, const ProgressCallback &progress)
{
    FeatureInputs inputs;
    inputs.signalNames = dataset.info().signalNames;
    const auto n = size_t(dataset.size());
    inputs.features.resize(n);
    inputs.signals.resize(n);
    inputs.problems.resize(n);
    for (int i = 0; i < dataset.size(); ++i) {
        if (!reportProgress(progress, i, dataset.size(), QStringLiteral("reading features")))
            throw Cancelled();
        const TrajectoryInfo &info = dataset.trajectory(i);
        QString &problem = inputs.problems[size_t(i)];
        if (!info.problems.isEmpty()) {
            problem = info.problems.first();
            continue;
        }
        try {
            TrajectoryData data = dataset.loadTrajectory(i);
            if (data.features.cols() == 0)
                problem = QStringLiteral("no features");
            inputs.features[size_t(i)] = std::move(data.features);
            for (const QString &name : inputs.signalNames)
                if (auto it = data.signals.find(name); it != data.signals.end())
                    inputs.signals[size_t(i)][name] = std::move(it->second);
        } catch (const DataError &e) {
            problem = e.text();
        }
    }
    reportProgress(progress, dataset.size(), dataset.size(), QStringLiteral("reading features"));
    return inputs;
}

RowMatrixXf sampleFeatureRows(const std::vector<RowMatrixXf> &features, int maxRows, int *trajectories)
{
    long long total = 0;
    Eigen::Index width = 0;
    for (const RowMatrixXf &f : features) {
        total += f.rows();
        width = std::max(width, f.cols());
    }
    const double share = total > maxRows ? double(std::max(1, maxRows)) / double(total) : 1.0;
    std::vector<std::pair<const RowMatrixXf *, Eigen::Index>> picks; // (trajectory, rows taken)
    Eigen::Index rows = 0;
    for (const RowMatrixXf &f : features) {
        if (f.rows() == 0 || f.cols() != width)
            continue;
        const Eigen::Index take = std::clamp<Eigen::Index>(Eigen::Index(std::lround(share * double(f.rows()))), 1, f.rows());
        picks.emplace_back(&f, take);
        rows += take;
    }
    if (trajectories)
        *trajectories = int(picks.size());
    RowMatrixXf sample(rows, width);
    Eigen::Index next = 0;
    for (const auto &[f, take] : picks)
        for (Eigen::Index i = 0; i < take; ++i) // the middle of each of `take` equal stretches
            sample.row(next++) = f->row(Eigen::Index((double(i) + 0.5) * double(f->rows()) / double(take)));
    return sample;
}

FeatureOverview summarizeFeatures(const FeatureInputs &inputs, const FeatureOverviewOptions &options)
{
    FeatureOverview overview;
    overview.signalNames = inputs.signalNames;
    overview.standardizedColumns = options.standardizeColumns;
    Eigen::Index width = 0;
    for (const RowMatrixXf &f : inputs.features)
        width = std::max(width, f.cols());
    const std::vector<RowMatrixXf> scaled = options.standardizeColumns ? standardizedColumns(inputs.features, width) : std::vector<RowMatrixXf>();
    const std::vector<RowMatrixXf> &features = options.standardizeColumns ? scaled : inputs.features;
    overview.components = fitPrincipalComponents(sampleFeatureRows(features, options.maxSampleRows, &overview.sampledTrajectories),
                                                 options.components);
    for (const QString &name : inputs.signalNames) {
        std::vector<Eigen::VectorXf> series;
        for (const auto &signals : inputs.signals)
            if (auto it = signals.find(name); it != signals.end())
                series.push_back(it->second);
        overview.signalScales.push_back(scaleOf(series));
    }
    overview.tracks.resize(features.size());
    for (size_t i = 0; i < features.size(); ++i) {
        FeatureTrack &track = overview.tracks[i];
        track.problem = inputs.problems[i];
        const RowMatrixXf &rows = features[i];
        if (track.problem.isEmpty() && rows.cols() != overview.components.dimension())
            track.problem = QStringLiteral("%1 features where the dataset has %2").arg(rows.cols()).arg(overview.components.dimension());
        if (track.problem.isEmpty() && overview.components.count() == 0)
            track.problem = QStringLiteral("the features do not vary over the dataset");
        if (track.problem.isEmpty())
            track.components = standardizedScores(overview.components, rows);
        for (int s = 0; s < int(inputs.signalNames.size()); ++s) {
            const auto it = inputs.signals[i].find(inputs.signalNames[s]);
            const bool present = it != inputs.signals[i].end();
            track.signals.push_back(present ? it->second : Eigen::VectorXf());
            track.signalScores.push_back(present ? standardized(it->second, overview.signalScales[size_t(s)]) : Eigen::VectorXf());
        }
    }
    overview.lineLimit = lineLimitOf(overview.tracks, overview.components.count());
    return overview;
}

FeatureOverview buildFeatureOverview(const RolloutDataset &dataset, const FeatureOverviewOptions &options, const ProgressCallback &progress)
{
    FeatureOverviewOptions chosen = options;
    chosen.standardizeColumns = options.standardizeColumns || !dataset.info().featureFields.isEmpty();
    return summarizeFeatures(loadFeatureInputs(dataset, progress), chosen);
}

} // namespace failurespot
