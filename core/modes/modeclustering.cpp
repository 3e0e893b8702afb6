#include "modeclustering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>

namespace failurespot {

namespace {

constexpr int kRestarts = 10;
constexpr int kIterations = 100;
constexpr double kNameThreshold = 0.5;

// Uniform in [0, 1) from the raw 64-bit stream: std::uniform_real_distribution is
// implementation-defined, this is not.
double uniform(std::mt19937_64 &rng)
{
    return double(rng() >> 11) * 0x1.0p-53;
}

struct KMeansResult
{
    std::vector<int> assignment;
    Eigen::MatrixXd centroids;
    double inertia = std::numeric_limits<double>::infinity();
};

// x: n x F, rows are trajectories.
Eigen::MatrixXd seedPlusPlus(const Eigen::MatrixXd &x, int k, std::mt19937_64 &rng)
{
    const Eigen::Index n = x.rows();
    Eigen::MatrixXd c(k, x.cols());
    c.row(0) = x.row(Eigen::Index(uniform(rng) * double(n)));
    Eigen::VectorXd d2 = (x.rowwise() - c.row(0)).rowwise().squaredNorm();
    for (int j = 1; j < k; ++j) {
        const double total = d2.sum();
        Eigen::Index pick = 0;
        if (total > 0.0) {
            double u = uniform(rng) * total;
            while (pick + 1 < n && u >= d2[pick])
                u -= d2[pick++];
        } else {
            pick = Eigen::Index(uniform(rng) * double(n));
        }
        c.row(j) = x.row(pick);
        d2 = d2.cwiseMin((x.rowwise() - c.row(j)).rowwise().squaredNorm());
    }
    return c;
}

KMeansResult lloyd(const Eigen::MatrixXd &x, Eigen::MatrixXd c)
{
    const Eigen::Index n = x.rows();
    const int k = int(c.rows());
    KMeansResult r;
    r.assignment.assign(size_t(n), -1);
    for (int it = 0; it < kIterations; ++it) {
        bool changed = false;
        r.inertia = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
            Eigen::Index best = 0;
            const double d = (c.rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&best);
            r.inertia += d;
            changed = changed || r.assignment[size_t(i)] != int(best);
            r.assignment[size_t(i)] = int(best);
        }
        if (!changed)
            break;
        Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, x.cols());
        std::vector<int> count(size_t(k), 0);
        for (Eigen::Index i = 0; i < n; ++i) {
            sum.row(r.assignment[size_t(i)]) += x.row(i);
            ++count[size_t(r.assignment[size_t(i)])];
        }
        for (int j = 0; j < k; ++j) {
            if (count[size_t(j)] > 0) {
                c.row(j) = sum.row(j) / double(count[size_t(j)]);
                continue;
            }
            // An empty cluster takes the point furthest from its centroid, so k stays k.
            Eigen::Index far = 0;
            double worst = -1.0;
            for (Eigen::Index i = 0; i < n; ++i) {
                const double d = (x.row(i) - c.row(r.assignment[size_t(i)])).squaredNorm();
                if (d > worst) {
                    worst = d;
                    far = i;
                }
            }
            c.row(j) = x.row(far);
        }
    }
    r.centroids = c;
    return r;
}

double meanSilhouette(const Eigen::MatrixXd &x, const std::vector<int> &assignment, int k)
{
    const Eigen::Index n = x.rows();
    std::vector<int> size(size_t(k), 0);
    for (const int a : assignment)
        ++size[size_t(a)];
    double total = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const int own = assignment[size_t(i)];
        if (size[size_t(own)] < 2)
            continue; // a singleton's silhouette is 0 by convention
        std::vector<double> sum(size_t(k), 0.0);
        for (Eigen::Index j = 0; j < n; ++j)
            if (j != i)
                sum[size_t(assignment[size_t(j)])] += (x.row(i) - x.row(j)).norm();
        const double a = sum[size_t(own)] / double(size[size_t(own)] - 1);
        double b = std::numeric_limits<double>::infinity();
        for (int c = 0; c < k; ++c)
            if (c != own && size[size_t(c)] > 0)
                b = std::min(b, sum[size_t(c)] / double(size[size_t(c)]));
        // With every other cluster empty (identical inputs leave k-means with empty clusters)
        // there is no neighbour to compare with: 0, as for a singleton, never inf/inf = NaN.
        if (!std::isfinite(b))
            continue;
        const double m = std::max(a, b);
        total += m > 0.0 ? (b - a) / m : 0.0;
    }
    return total / double(n);
}

// Magnitudes, variances and path lengths are scale statistics that span orders of magnitude
// (a frozen arm moves ~1e-3 per step, a healthy one ~1e-2, a swing ~3e-2): their ratios matter,
// not their differences, and raw z-scores would let a few extreme variances take whole
// clusters. They are compared on a log scale; the offset (5 % of the feature's mean) keeps
// exact zeros from running off to minus infinity.
void logScaleStatistics(Eigen::MatrixXd &x)
{
    if (x.rows() == 0)
        return;
    for (const ModeFeature f : {ModeFeature::ConsistencyMean, ModeFeature::ExecMagnitudeMean,
                                ModeFeature::MagnitudeMean, ModeFeature::ExecMagnitudeVar, ModeFeature::MagnitudeVar,
                                ModeFeature::PathLength, ModeFeature::NetDisplacement}) {
        auto col = x.col(Eigen::Index(f));
        const double m = col.cwiseMax(0.0).mean();
        const double offset = m > 0.0 ? 0.05 * m : 1.0;
        col = (col.cwiseMax(0.0).array() + offset).log().matrix();
    }
}

void nameClusters(ModeClustering &c)
{
    c.names.clear();
    c.descriptions.clear();
    for (Eigen::Index j = 0; j < c.centroids.rows(); ++j) {
        const Eigen::VectorXd z = c.centroids.row(j).transpose();
        c.names.push_back(clusterModeName(z));
        c.descriptions.push_back(describeCentroid(z));
    }
}

} // namespace

ModeClustering clusterModes(const std::vector<ModeFeatures> &features, unsigned seed, int kMin, int kMax)
{
    const Eigen::Index n = Eigen::Index(features.size());
    Eigen::MatrixXd x(n, kModeFeatureCount);
    for (Eigen::Index i = 0; i < n; ++i)
        for (int f = 0; f < kModeFeatureCount; ++f)
            x(i, f) = features[size_t(i)].values[size_t(f)];
    logScaleStatistics(x);
    ModeClustering out;
    out.mean = n > 0 ? Eigen::VectorXd(x.colwise().mean().transpose()) : Eigen::VectorXd::Zero(kModeFeatureCount);
    out.scale = Eigen::VectorXd::Ones(kModeFeatureCount);
    for (int f = 0; f < kModeFeatureCount && n > 0; ++f) {
        const double sd = std::sqrt((x.col(f).array() - out.mean[f]).square().mean());
        out.scale[f] = sd > 1e-12 ? sd : 1.0;
        x.col(f) = (x.col(f).array() - out.mean[f]) / out.scale[f];
        if (sd <= 1e-12)
            x.col(f).setZero();
    }
    kMin = std::max(kMin, 2);
    kMax = std::min<int>(kMax, int(n) - 1);
    auto oneCluster = [&](const QString &why) {
        out.k = 1;
        out.assignment.assign(size_t(n), 0);
        out.centroids = Eigen::MatrixXd::Zero(1, kModeFeatureCount);
        out.silhouette = 0.0;
        out.criterion = why;
        nameClusters(out);
        return out;
    };
    if (n < kMin + 1 || kMax < kMin)
        return oneCluster(QStringLiteral("one cluster: %1 inputs are too few to compare k >= %2").arg(n).arg(kMin));
    if ((x.rowwise() - x.row(0)).rowwise().squaredNorm().maxCoeff() <= 1e-24)
        return oneCluster(QStringLiteral("one cluster: all %1 inputs have the same statistics").arg(n));
    std::mt19937_64 rng(seed);
    double bestSilhouette = -std::numeric_limits<double>::infinity();
    QStringList tried;
    for (int k = kMin; k <= kMax; ++k) {
        KMeansResult best;
        for (int r = 0; r < kRestarts; ++r) {
            KMeansResult run = lloyd(x, seedPlusPlus(x, k, rng));
            if (run.inertia < best.inertia)
                best = std::move(run);
        }
        const double s = meanSilhouette(x, best.assignment, k);
        tried << QStringLiteral("k=%1: %2").arg(k).arg(s, 0, 'f', 3);
        if (s > bestSilhouette) {
            bestSilhouette = s;
            out.k = k;
            out.assignment = best.assignment;
            out.centroids = best.centroids;
        }
    }
    if (out.assignment.size() != size_t(n)) // no k gave a usable silhouette
        return oneCluster(QStringLiteral("one cluster: no k in [%1, %2] separates the inputs (%3)")
                              .arg(kMin).arg(kMax).arg(tried.join(QStringLiteral(", "))));
    out.silhouette = bestSilhouette;
    out.criterion = QStringLiteral("k = %1, the highest mean silhouette over k-means++ (%2 restarts) with %3")
                        .arg(out.k).arg(kRestarts).arg(tried.join(QStringLiteral(", ")));
    nameClusters(out);
    return out;
}

QString clusterModeName(const Eigen::Ref<const Eigen::VectorXd> &z)
{
    auto at = [&](ModeFeature f) { return z[Eigen::Index(f)]; };
    const std::pair<double, QString> scores[] = {
        {std::max(at(ModeFeature::Repetition), at(ModeFeature::GripperToggling)), QStringLiteral("repeated-grasp")},
        {-(at(ModeFeature::PathLength) + at(ModeFeature::ExecMagnitudeMean)) / 2.0, QStringLiteral("stagnation")},
        {(at(ModeFeature::PathLength) + at(ModeFeature::ExecMagnitudeVar) - at(ModeFeature::Straightness)) / 3.0,
         QStringLiteral("swinging")},
        {at(ModeFeature::Straightness), QStringLiteral("drop")},
    };
    const auto best = std::max_element(std::begin(scores), std::end(scores),
                                       [](const auto &a, const auto &b) { return a.first < b.first; });
    return best->first >= kNameThreshold ? best->second : QStringLiteral("other");
}

QString describeCentroid(const Eigen::Ref<const Eigen::VectorXd> &z)
{
    std::vector<int> order(size_t(z.size()));
    for (size_t f = 0; f < order.size(); ++f)
        order[f] = int(f);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(z[a]) > std::abs(z[b]); });
    QStringList parts;
    for (const int f : order) {
        if (parts.size() == 3 || std::abs(z[f]) < kNameThreshold)
            break;
        parts << QStringLiteral("%1 %2 (%3%4 sd)")
                     .arg(z[f] > 0 ? QStringLiteral("high") : QStringLiteral("low"), modeFeatureNames().at(f),
                          z[f] > 0 ? QStringLiteral("+") : QString())
                     .arg(z[f], 0, 'f', 1);
    }
    return parts.isEmpty() ? QStringLiteral("close to the average") : parts.join(QStringLiteral(", "));
}

std::vector<QString> suggestModes(const ModeClustering &c, const std::vector<QString> &tags)
{
    std::map<int, std::map<QString, int>> tagged;
    for (size_t i = 0; i < c.assignment.size() && i < tags.size(); ++i)
        if (!tags[i].isEmpty())
            ++tagged[c.assignment[i]][tags[i]];
    std::vector<QString> out;
    out.reserve(c.assignment.size());
    for (const int cluster : c.assignment) {
        const auto it = tagged.find(cluster);
        if (it == tagged.end()) {
            out.push_back(size_t(cluster) < c.names.size() ? c.names[size_t(cluster)] : QStringLiteral("other"));
            continue;
        }
        // std::map iterates alphabetically and max_element keeps the first maximum: ties go to
        // the alphabetically first tag.
        const auto best = std::max_element(it->second.begin(), it->second.end(),
                                           [](const auto &x, const auto &y) { return x.second < y.second; });
        out.push_back(best->first);
    }
    return out;
}

} // namespace failurespot
