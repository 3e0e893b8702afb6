#include "modefeatures.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

constexpr int kMinWindow = 4;
constexpr int kMinLag = 2, kMaxLag = 6;
constexpr double kTiny = 1e-12;

double mean(const Eigen::Ref<const Eigen::VectorXf> &v)
{
    return v.size() == 0 ? 0.0 : double(v.cast<double>().mean());
}

double variance(const Eigen::Ref<const Eigen::VectorXf> &v)
{
    if (v.size() < 2)
        return 0.0;
    const Eigen::VectorXd d = v.cast<double>().array() - v.cast<double>().mean();
    return d.squaredNorm() / double(v.size());
}

// Least-squares slope of v against its index.
double slope(const Eigen::Ref<const Eigen::VectorXf> &v)
{
    const Eigen::Index n = v.size();
    if (n < 2)
        return 0.0;
    const double tMean = 0.5 * double(n - 1), vMean = mean(v);
    double num = 0.0, den = 0.0;
    for (Eigen::Index t = 0; t < n; ++t) {
        num += (double(t) - tMean) * (double(v[t]) - vMean);
        den += (double(t) - tMean) * (double(t) - tMean);
    }
    return num / den;
}

// The executed actions from timestamp `begin` on, one row per env step.
RowMatrixXf executedActions(const TrajectoryData &data, int begin)
{
    const Eigen::Index T = data.chunks.rows();
    const int D = data.actionDim;
    if (data.actions.rows() > 0 && data.envStep.size() == size_t(T) && begin < T) {
        const Eigen::Index first = std::clamp<Eigen::Index>(data.envStep[size_t(begin)], 0, data.actions.rows());
        return data.actions.bottomRows(data.actions.rows() - first);
    }
    RowMatrixXf out(std::max<Eigen::Index>(T - begin, 0), D);
    for (Eigen::Index t = begin; t < T; ++t)
        out.row(t - begin) = data.chunks.row(t).head(D);
    return out;
}

double gripperToggling(const RowMatrixXf &actions)
{
    if (actions.cols() == 0 || actions.rows() < 2)
        return 0.0;
    const Eigen::Index g = actions.cols() - 1;
    int changes = 0;
    for (Eigen::Index n = 1; n < actions.rows(); ++n)
        changes += (actions(n - 1, g) > 0.0f) != (actions(n, g) > 0.0f);
    return double(changes) / double(actions.rows());
}

// The gripper is left out of the cosine: its +-1 dwarfs the centimetre-scale motion and would
// make every pair of chunks with the same gripper state look alike (a frozen arm included).
double repetition(const TrajectoryData &data, int begin)
{
    const Eigen::Index T = data.chunks.rows();
    const int D = data.actionDim, H = data.chunkSize;
    const int motionDims = D >= 2 ? D - 1 : D;
    if (motionDims == 0 || H <= 0)
        return 0.0;
    auto motion = [&](Eigen::Index t) {
        Eigen::VectorXd v(Eigen::Index(H) * motionDims);
        for (int h = 0; h < H; ++h)
            v.segment(Eigen::Index(h) * motionDims, motionDims) =
                data.chunks.row(t).segment(Eigen::Index(h) * D, motionDims).cast<double>().transpose();
        return v;
    };
    double best = 0.0;
    bool any = false;
    for (int lag = kMinLag; lag <= kMaxLag; ++lag) {
        double sum = 0.0;
        int pairs = 0;
        for (Eigen::Index t = begin; t + lag < T; ++t) {
            const Eigen::VectorXd a = motion(t), b = motion(t + lag);
            const double norms = a.norm() * b.norm();
            sum += norms > kTiny ? a.dot(b) / norms : 0.0;
            ++pairs;
        }
        if (pairs == 0)
            continue;
        const double m = sum / pairs;
        best = any ? std::max(best, m) : m;
        any = true;
    }
    return best;
}

} // namespace

const QStringList &modeFeatureNames()
{
    static const QStringList names = {
        QStringLiteral("consistency"),        QStringLiteral("consistency trend"),
        QStringLiteral("executed magnitude"), QStringLiteral("chunk magnitude"),
        QStringLiteral("executed magnitude variance"), QStringLiteral("chunk magnitude variance"),
        QStringLiteral("gripper toggling"),   QStringLiteral("repetition"),
        QStringLiteral("path length"),        QStringLiteral("net displacement"),
        QStringLiteral("straightness"),
    };
    return names;
}

ModeFeatures modeFeatures(const TrajectoryData &data, const ActionSignals &signals, int onset)
{
    ModeFeatures out;
    out.values.assign(size_t(kModeFeatureCount), 0.0);
    const Eigen::Index T = std::min({data.chunks.rows(), signals.consistency.size(), signals.magnitude.size(),
                                     signals.execMagnitude.size()});
    if (T == 0)
        return out;
    const int start = onset < 0 ? int(T / 2) : onset;
    const int begin = std::clamp(start, 0, int(std::max<Eigen::Index>(T - kMinWindow, 0)));
    const Eigen::Index n = T - begin;
    auto set = [&](ModeFeature f, double v) { out.values[size_t(f)] = std::isfinite(v) ? v : 0.0; };

    set(ModeFeature::ConsistencyMean, mean(signals.consistency.segment(begin, n)));
    set(ModeFeature::ConsistencyTrend, slope(signals.consistency.segment(begin, n)));
    set(ModeFeature::ExecMagnitudeMean, mean(signals.execMagnitude.segment(begin, n)));
    set(ModeFeature::MagnitudeMean, mean(signals.magnitude.segment(begin, n)));
    set(ModeFeature::ExecMagnitudeVar, variance(signals.execMagnitude.segment(begin, n)));
    set(ModeFeature::MagnitudeVar, variance(signals.magnitude.segment(begin, n)));
    if (data.actionDim == 0)
        return out;

    const RowMatrixXf executed = executedActions(data, begin);
    set(ModeFeature::GripperToggling, gripperToggling(executed));
    set(ModeFeature::Repetition, repetition(data, begin));
    const Eigen::Index dims = std::min<Eigen::Index>(3, executed.cols());
    if (executed.rows() > 0 && dims > 0) {
        const Eigen::MatrixXd moves = executed.leftCols(dims).cast<double>();
        const double path = moves.rowwise().norm().sum();
        const double net = moves.colwise().sum().norm();
        const double steps = double(executed.rows());
        set(ModeFeature::PathLength, path / steps);
        set(ModeFeature::NetDisplacement, net / steps);
        set(ModeFeature::Straightness, path > kTiny ? net / path : 0.0);
    }
    return out;
}

} // namespace failurespot
